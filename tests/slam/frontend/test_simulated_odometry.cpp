// SimulatedOdometry: exact ground truth at zero drift, determinism from the seed, and a
// covariance consistent with the drift it draws (Monte-Carlo NEES over seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "slam/frontend/simulated_odometry.h"

namespace regolith::slam {
namespace {

/// A rover-like ground-truth path: an S-curve with gentle roll/pitch, pose every 0.1 m.
std::vector<Eigen::Isometry3d> GroundTruthPath(int steps) {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < steps; ++k) {
    const double s = 0.1 * k, yaw = 0.6 * std::sin(0.15 * s);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(0.05 * std::sin(0.7 * s), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(0.04 * std::cos(0.5 * s), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(s, 4.0 * (1.0 - std::cos(0.15 * s)), 0.2 * std::sin(0.3 * s));
    poses.push_back(T);
  }
  return poses;
}

constexpr int64_t kFrameNs = 100'000'000;

TEST(SimulatedOdometry, ZeroDriftReproducesGroundTruthExactly) {
  SimulatedOdometryConfig config;
  config.sigma_yaw_rad_sqrt_m = config.sigma_roll_pitch_rad_sqrt_m = 0.0;
  config.sigma_xy_m_sqrt_m = config.sigma_z_m_sqrt_m = 0.0;
  SimulatedOdometry odometry(config);
  const auto path = GroundTruthPath(200);
  for (size_t k = 0; k < path.size(); ++k) {
    const OdometryEstimate e = odometry.Update(static_cast<int64_t>(k) * kFrameNs, path[k]);
    ASSERT_TRUE(e.valid) << e.reason;
    EXPECT_TRUE(e.T_odom_body.matrix() == path[k].matrix()) << "frame " << k << " differs from GT";
    EXPECT_TRUE(e.cov.isZero(0.0)) << "frame " << k << " has non-zero covariance";
    EXPECT_NEAR((e.gravity_body - path[k].linear().transpose() * -Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  }
  double length_m = 0.0;
  for (size_t k = 1; k < path.size(); ++k) length_m += (path[k].translation() - path[k - 1].translation()).norm();
  EXPECT_NEAR(odometry.distance_m(), length_m, 1e-9) << "ground-truth path length";
}

TEST(SimulatedOdometry, DeterministicFromTheSeed) {
  const auto path = GroundTruthPath(50);
  auto run = [&](uint64_t seed) {
    SimulatedOdometryConfig config;
    config.seed = seed;
    SimulatedOdometry odometry(config);
    OdometryEstimate e;
    for (size_t k = 0; k < path.size(); ++k) e = odometry.Update(static_cast<int64_t>(k) * kFrameNs, path[k]);
    return e.T_odom_body;
  };
  EXPECT_TRUE(run(3).matrix() == run(3).matrix()) << "same seed, same drift";
  EXPECT_FALSE(run(3).matrix() == run(4).matrix()) << "different seeds, different drift";
}

// NEES of ξ = T_est⁻¹·T_gt against the reported Σ follows χ²(6): mean 6 over many seeds.
TEST(SimulatedOdometry, DriftStatisticsMatchTheReportedCovariance) {
  SimulatedOdometryConfig config;
  config.sigma_yaw_rad_sqrt_m = 0.01;  // larger than default: exercises the yaw lever arm
  config.sigma_roll_pitch_rad_sqrt_m = 0.002;
  const auto path = GroundTruthPath(251);  // 25 m
  const int seeds = 400;
  const std::vector<int> checkpoints = {50, 150, 250};
  std::vector<double> nees_sum(checkpoints.size(), 0.0);
  std::vector<Vector6d> sq_sum(checkpoints.size(), Vector6d::Zero());
  std::vector<Matrix6d> cov(checkpoints.size());
  for (int seed = 0; seed < seeds; ++seed) {
    config.seed = static_cast<uint64_t>(seed);
    SimulatedOdometry odometry(config);
    size_t c = 0;
    for (int k = 0; k < static_cast<int>(path.size()); ++k) {
      const OdometryEstimate e = odometry.Update(k * kFrameNs, path[k]);
      if (c < checkpoints.size() && k == checkpoints[c]) {
        const Vector6d xi = Ominus(path[k], e.T_odom_body);  // T_gt = T_est·Exp(ξ)
        nees_sum[c] += xi.dot(e.cov.ldlt().solve(xi));
        sq_sum[c] += xi.cwiseAbs2();
        cov[c] = e.cov;  // the same for every seed up to the tiny drift of the mean
        ++c;
      }
    }
  }
  for (size_t c = 0; c < checkpoints.size(); ++c) {
    const double nees = nees_sum[c] / seeds;  // E = 6, sd of the mean = sqrt(12/400) = 0.17
    RecordProperty("nees_frame_" + std::to_string(checkpoints[c]), std::to_string(nees));
    EXPECT_GT(nees, 5.4) << "frame " << checkpoints[c] << ": covariance too large, NEES " << nees;
    EXPECT_LT(nees, 6.6) << "frame " << checkpoints[c] << ": covariance too small, NEES " << nees;
    for (int i = 0; i < 6; ++i) {
      const double ratio = sq_sum[c][i] / seeds / cov[c](i, i);  // sd of the ratio ≈ 0.07
      EXPECT_NEAR(ratio, 1.0, 0.25) << "frame " << checkpoints[c] << ", tangent component " << i;
    }
  }
}

// MotionSince: NEES of the relative motion between two frames against the Σ it reports, for
// short and long spans and spans that start after the tilt error has reached its stationary σ.
TEST(SimulatedOdometry, MotionSinceStatisticsMatchItsCovariance) {
  SimulatedOdometryConfig config;
  config.sigma_yaw_rad_sqrt_m = 0.01;
  config.sigma_roll_pitch_rad_sqrt_m = 0.004;  // tilt saturates at 0.3° within ≈ 2 m
  const auto path = GroundTruthPath(301);
  const int seeds = 400;
  const std::vector<std::pair<int, int>> spans = {{0, 60}, {100, 130}, {150, 300}, {200, 300}};
  std::vector<double> nees(spans.size(), 0.0);
  for (int seed = 0; seed < seeds; ++seed) {
    config.seed = static_cast<uint64_t>(seed);
    SimulatedOdometry odometry(config);
    std::vector<OdometryEstimate> e;
    for (int k = 0; k < static_cast<int>(path.size()); ++k) {
      e.push_back(odometry.Update(k * kFrameNs, path[k]));
      for (size_t c = 0; c < spans.size(); ++c) {
        if (spans[c].second != k) continue;
        const int i = spans[c].first;
        const OdometryMotion m = odometry.MotionSince(i * kFrameNs);
        ASSERT_TRUE(m.valid) << m.reason;
        ASSERT_EQ(m.t_to_ns, k * kFrameNs);
        ASSERT_TRUE(m.T_from_to.T.isApprox(e[i].T_odom_body.inverse() * e[k].T_odom_body, 1e-12));
        const Vector6d zeta = Ominus(path[i].inverse() * path[k], m.T_from_to.T);
        nees[c] += zeta.dot(m.T_from_to.cov.ldlt().solve(zeta)) / seeds;
      }
    }
  }
  for (size_t c = 0; c < spans.size(); ++c) {  // E = 6, sd of the mean 0.17
    const std::string span = std::to_string(spans[c].first) + "→" + std::to_string(spans[c].second);
    RecordProperty("nees_motion_" + span, std::to_string(nees[c]));
    EXPECT_GT(nees[c], 5.4) << "frames " << span << ": covariance too large, NEES " << nees[c];
    EXPECT_LT(nees[c], 6.6) << "frames " << span << ": covariance too small, NEES " << nees[c];
  }
}

TEST(SimulatedOdometry, MotionSinceAnUnknownTimeIsInvalidWithItsReason) {
  SimulatedOdometry odometry(SimulatedOdometryConfig{});
  const auto path = GroundTruthPath(3);
  for (int k = 0; k < 3; ++k) odometry.Update(k * kFrameNs, path[k]);
  const OdometryMotion m = odometry.MotionSince(kFrameNs / 2);
  EXPECT_FALSE(m.valid);
  EXPECT_NE(m.reason.find("no frame at t_ns=50000000"), std::string::npos) << m.reason;
  const OdometryMotion self = odometry.MotionSince(2 * kFrameNs);
  ASSERT_TRUE(self.valid) << self.reason;
  EXPECT_LT(self.T_from_to.cov.norm(), 1e-12 * odometry.Update(3 * kFrameNs, path[2]).cov.norm())
      << "no motion since the latest frame";
}

// Roll and pitch errors are Ornstein–Uhlenbeck (bounded by gravity), yaw a random walk: over
// 250 seeds the world-frame tilt variance is the stationary σ² at 75 m and at 150 m, while the
// yaw variance doubles; the reported covariance says the same.
TEST(SimulatedOdometry, RollAndPitchStayBoundedWhileYawDriftsAsARandomWalk) {
  SimulatedOdometryConfig config;
  config.sigma_roll_pitch_rad_sqrt_m = 0.002;  // an unbounded walk would reach 1.4° at 150 m
  const double sigma_s = config.roll_pitch_stationary_sigma_rad;
  const auto path = GroundTruthPath(1501);  // 150 m
  const int seeds = 250;
  Eigen::Vector3d var100 = Eigen::Vector3d::Zero(), var200 = Eigen::Vector3d::Zero();
  Matrix6d cov100, cov200;
  for (int seed = 0; seed < seeds; ++seed) {
    config.seed = static_cast<uint64_t>(seed);
    SimulatedOdometry odometry(config);
    for (int k = 0; k < static_cast<int>(path.size()); ++k) {
      const OdometryEstimate e = odometry.Update(k * kFrameNs, path[k]);
      if (k != 750 && k != 1500) continue;
      const Eigen::Vector3d dtheta = LogSO3(path[k].linear() * e.T_odom_body.linear().transpose());  // world
      (k == 750 ? var100 : var200) += dtheta.cwiseAbs2() / seeds;
      (k == 750 ? cov100 : cov200) = e.cov;
    }
  }
  for (int axis = 0; axis < 2; ++axis) {  // sd of a variance estimate from 250 samples ≈ 9 %
    EXPECT_NEAR(var100[axis] / (sigma_s * sigma_s), 1.0, 0.3) << "tilt axis " << axis << " at 75 m";
    EXPECT_NEAR(var200[axis] / (sigma_s * sigma_s), 1.0, 0.3) << "tilt axis " << axis << " at 150 m";
  }
  EXPECT_NEAR(var200[2] / var100[2], 2.0, 0.5) << "yaw is a random walk in distance";
  const Matrix3d R100 = path[750].linear(), R200 = path[1500].linear();  // body → world tilt
  const Matrix3d tilt100 = R100 * cov100.topLeftCorner<3, 3>() * R100.transpose();
  const Matrix3d tilt200 = R200 * cov200.topLeftCorner<3, 3>() * R200.transpose();
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_NEAR(tilt100(axis, axis) / (sigma_s * sigma_s), 1.0, 0.1) << "reported tilt variance, axis " << axis;
    EXPECT_NEAR(tilt200(axis, axis) / (sigma_s * sigma_s), 1.0, 0.1) << "reported tilt variance, axis " << axis;
  }
  EXPECT_NEAR(tilt200(2, 2) / tilt100(2, 2), 2.0, 0.1) << "reported yaw variance grows linearly";
}

TEST(SimulatedOdometry, ProcessFrameInterpolatesFedGroundTruth) {
  SimulatedOdometryConfig config;
  config.sigma_yaw_rad_sqrt_m = config.sigma_roll_pitch_rad_sqrt_m = 0.0;
  config.sigma_xy_m_sqrt_m = config.sigma_z_m_sqrt_m = 0.0;
  SimulatedOdometry odometry(config);
  const auto path = GroundTruthPath(3);
  for (int k = 0; k < 3; ++k) odometry.AddGroundTruth(k * kFrameNs, path[k]);
  StereoFrame frame;
  frame.t_ns = -5;
  EXPECT_FALSE(odometry.ProcessFrame(frame).valid) << "before the first ground truth";
  EXPECT_NE(odometry.ProcessFrame(frame).reason.find("no ground truth"), std::string::npos);
  frame.t_ns = 0;
  EXPECT_TRUE(odometry.ProcessFrame(frame).T_odom_body.matrix() == path[0].matrix());
  frame.t_ns = kFrameNs / 2;
  const OdometryEstimate mid = odometry.ProcessFrame(frame);
  ASSERT_TRUE(mid.valid) << mid.reason;
  EXPECT_NEAR((mid.T_odom_body.translation() - 0.5 * (path[0].translation() + path[1].translation())).norm(), 0.0, 1e-12);
  EXPECT_FALSE(odometry.ProcessFrame(frame).valid) << "time must increase";
  EXPECT_EQ(odometry.Name(), "simulated");
}

TEST(SimulatedOdometry, StandingStillAddsNoDrift) {
  SimulatedOdometry odometry(SimulatedOdometryConfig{});
  const Eigen::Isometry3d T = GroundTruthPath(2)[1];
  OdometryEstimate e;
  for (int k = 0; k < 20; ++k) e = odometry.Update(k * kFrameNs, T);
  EXPECT_TRUE(e.T_odom_body.matrix() == T.matrix()) << "drift grows with distance, not time";
  EXPECT_TRUE(e.cov.isZero(0.0));
}

}  // namespace
}  // namespace regolith::slam
