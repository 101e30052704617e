// SimulatedOdometry: exact ground truth at zero drift, determinism from the seed, and a
// covariance consistent with the drift it draws (Monte-Carlo NEES over seeds).
#include <gtest/gtest.h>

#include <cmath>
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
