// SubmapBuilder: submaps close on their path-length and uncertainty thresholds, keyframes
// follow the translation/rotation thresholds, clouds land in the gravity-aligned submap frame.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "slam/frontend/simulated_odometry.h"
#include "slam/submap/submap_builder.h"
#include "tests/slam/submap/rover_scene.h"

namespace regolith::slam {
namespace {

constexpr int64_t kFrameNs = 100'000'000;

SimulatedOdometryConfig ZeroDrift() {
  SimulatedOdometryConfig c;
  c.sigma_yaw_rad_sqrt_m = c.sigma_roll_pitch_rad_sqrt_m = c.sigma_xy_m_sqrt_m = c.sigma_z_m_sqrt_m = 0.0;
  return c;
}

struct DriveLog {
  std::vector<std::shared_ptr<Submap>> submaps;
  std::vector<OdometryEstimate> odometry;
  std::vector<SubmapFrameResult> results;
};

/// Drives the builder along `path` (ground-truth body poses, one frame each).
DriveLog Drive(const std::vector<Eigen::Isometry3d>& path, const SubmapBuilderConfig& config,
          const SimulatedOdometryConfig& odom_config, double scale = 0.25) {
  const StereoCalibration calib = testing::MastCalibration(scale);
  const testing::TexturedPlane ground = testing::Ground();
  SimulatedOdometry odometry(odom_config);
  SubmapBuilder builder(config, calib);
  DriveLog run;
  for (size_t k = 0; k < path.size(); ++k) {
    const int64_t t_ns = static_cast<int64_t>(k) * kFrameNs;
    run.odometry.push_back(odometry.Update(t_ns, path[k]));
    run.results.push_back(
        builder.AddFrame(testing::ExactDepthFrame(ground, path[k], calib, t_ns), run.odometry.back(), odometry));
    EXPECT_TRUE(run.results.back().accepted) << run.results.back().reason;
    if (run.results.back().finished) run.submaps.push_back(run.results.back().finished);
  }
  if (auto last = builder.Finish()) run.submaps.push_back(last);
  return run;
}

/// Straight 0.1 m steps along x, then an in-place turn of `turn_rad` in `turn_steps` steps.
std::vector<Eigen::Isometry3d> StraightThenTurn(int steps, double turn_rad = 0.0, int turn_steps = 0) {
  std::vector<Eigen::Isometry3d> path;
  for (int k = 0; k < steps; ++k) path.push_back(testing::BodyPose(0.1 * k, 0.0, 0.0));
  for (int k = 1; k <= turn_steps; ++k)
    path.push_back(testing::BodyPose(0.1 * (steps - 1), 0.0, turn_rad * k / turn_steps));
  return path;
}

TEST(SubmapBuilder, NewSubmapWhenPathLengthExceedsItsThreshold) {
  SubmapBuilderConfig config;
  config.max_path_m = 2.0;
  const DriveLog run = Drive(StraightThenTurn(71), config, ZeroDrift());  // 7 m
  ASSERT_EQ(run.submaps.size(), 4u) << "7 m at 2 m per submap";
  for (size_t i = 0; i < run.submaps.size(); ++i) {
    const Submap& s = *run.submaps[i];
    EXPECT_EQ(s.id, static_cast<int>(i));
    EXPECT_LE(s.path_length_m, config.max_path_m) << "submap " << i;
    if (i + 1 < run.submaps.size()) {
      EXPECT_GT(s.path_length_m + 0.1 + 1e-9, config.max_path_m) << "submap " << i << " closed too early";
      EXPECT_EQ(s.close_reason.rfind("path_length", 0), 0u) << s.close_reason;
      const Submap& next = *run.submaps[i + 1];
      EXPECT_TRUE(next.T_prev_this.T.isApprox(s.T_world_submap.inverse() * next.T_world_submap, 1e-12));
      EXPECT_GT(next.first_t_ns, s.last_t_ns);
    }
    EXPECT_EQ(s.frames.front().t_ns, s.first_t_ns);
    EXPECT_EQ(s.frames.back().t_ns, s.last_t_ns);
    ASSERT_FALSE(s.keyframes.empty()) << "every submap starts with a keyframe";
    EXPECT_EQ(s.keyframes.front().t_ns, s.first_t_ns);
  }
  EXPECT_EQ(run.submaps.back()->close_reason, "end_of_sequence");
}

TEST(SubmapBuilder, NewSubmapWhenRelativeUncertaintyExceedsItsBound) {
  SubmapBuilderConfig config;
  config.max_position_sigma_m = 0.1;
  SimulatedOdometryConfig odom;
  odom.sigma_xy_m_sqrt_m = 0.05;  // σ ≈ 0.05·√s: crosses 0.1 m after ≈ 4 m, before 7 m
  const DriveLog run = Drive(StraightThenTurn(121), config, odom);  // 12 m
  ASSERT_GE(run.submaps.size(), 3u);
  for (size_t i = 0; i + 1 < run.submaps.size(); ++i) {
    const Submap& s = *run.submaps[i];
    EXPECT_EQ(s.close_reason.rfind("position_sigma", 0), 0u) << "submap " << i << ": " << s.close_reason;
    EXPECT_LT(s.path_length_m, config.max_path_m);
    const double sigma = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
        s.cov_submap_last.bottomRightCorner<3, 3>()).eigenvalues().maxCoeff());
    EXPECT_LE(sigma, config.max_position_sigma_m) << "submap " << i << " kept a frame beyond the bound";
    // The odometry edge carries the motion between the origins only, not the absolute drift.
    const Matrix6d& edge = run.submaps[i + 1]->T_prev_this.cov;
    EXPECT_GT(std::sqrt(edge(4, 4)), config.max_position_sigma_m * 0.9) << "edge " << i;
    EXPECT_LT(std::sqrt(edge(4, 4)), config.max_position_sigma_m * 1.3) << "edge " << i;
  }
}

TEST(SubmapBuilder, KeyframesFollowTranslationAndRotationThresholds) {
  SubmapBuilderConfig config;
  config.keyframe_translation_m = 0.45;
  config.keyframe_rotation_rad = 0.25;
  const DriveLog run = Drive(StraightThenTurn(31, 1.5, 15), config, ZeroDrift());  // 3 m, then 86° turn
  Eigen::Isometry3d T_last_kf = run.odometry.front().T_odom_body;
  int translation_kf = 0, rotation_kf = 0;
  for (size_t k = 0; k < run.results.size(); ++k) {
    const Eigen::Isometry3d T_delta = T_last_kf.inverse() * run.odometry[k].T_odom_body;
    const double dt = T_delta.translation().norm(), dr = Eigen::AngleAxisd(T_delta.linear()).angle();
    const bool expected = k == 0 || dt > config.keyframe_translation_m || dr > config.keyframe_rotation_rad;
    EXPECT_EQ(run.results[k].new_keyframe, expected) << "frame " << k << ": moved " << dt << " m, " << dr << " rad";
    if (run.results[k].new_keyframe) {
      T_last_kf = run.odometry[k].T_odom_body;
      translation_kf += dt > config.keyframe_translation_m;
      rotation_kf += dr > config.keyframe_rotation_rad;
    }
  }
  EXPECT_EQ(translation_kf, 6) << "3 m straight at 0.45 m per keyframe";
  EXPECT_EQ(rotation_kf, 5) << "1.5 rad turn in 0.1 rad steps, a keyframe every 0.3 rad";
}

TEST(SubmapBuilder, CloudAndFramesLieInTheGravityAlignedSubmapFrame) {
  std::vector<Eigen::Isometry3d> path;  // tilted rover on a curve
  for (int k = 0; k < 30; ++k) path.push_back(testing::BodyPose(0.1 * k, 0.002 * k * k, 0.05 * k, 0.06, -0.08));
  SubmapBuilderConfig config;
  const DriveLog run = Drive(path, config, ZeroDrift(), 0.5);
  ASSERT_EQ(run.submaps.size(), 1u);
  const Submap& s = *run.submaps[0];
  // Origin at the first body pose, z up, x = body x made horizontal (yaw kept, roll/pitch not).
  EXPECT_NEAR((s.T_world_submap.translation() - path[0].translation()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.T_world_submap.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.T_world_submap.linear().col(0).dot(path[0].linear().col(1)), 0.0, 0.01);
  for (size_t k = 0; k < s.frames.size(); ++k)
    EXPECT_TRUE((s.T_world_submap * s.frames[k].T_submap_body).isApprox(path[k], 1e-9)) << "frame " << k;
  ASSERT_GT(s.cloud->size(), 1000u);
  int off_plane = 0;
  for (const auto& p : *s.cloud) {
    const Eigen::Vector3d p_world = s.T_world_submap * p.getVector3fMap().cast<double>();
    off_plane += std::abs(p_world.z()) > 0.01;
  }
  EXPECT_EQ(off_plane, 0) << "submap cloud points off the ground plane (of " << s.cloud->size() << ")";
}

TEST(SubmapBuilder, SkipsFramesWithoutOdometryAndSaysWhy) {
  const StereoCalibration calib = testing::MastCalibration(0.25);
  SubmapBuilder builder(SubmapBuilderConfig{}, calib);
  OdometryEstimate bad;
  bad.reason = "no ground truth";
  const SimulatedOdometry odometry(ZeroDrift());
  const SubmapFrameResult r = builder.AddFrame(
      testing::ExactDepthFrame(testing::Ground(), Eigen::Isometry3d::Identity(), calib, 0), bad, odometry);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("no ground truth"), std::string::npos) << r.reason;
  EXPECT_EQ(builder.current(), nullptr);
  SubmapBuilderConfig config;
  config.voxel_leaf_m = 0.0;
  EXPECT_THROW(SubmapBuilder(config, calib), std::invalid_argument);
}

/// A tilted, turning rover on a slope (roll and pitch up to ≈ 0.2 rad), 0.1 m per frame.
std::vector<Eigen::Isometry3d> TiltedCurve(int steps) {
  std::vector<Eigen::Isometry3d> path;
  for (int k = 0; k < steps; ++k) {
    const double s = 0.1 * k;
    path.push_back(testing::BodyPose(s, 0.5 * std::sin(0.3 * s), 0.4 * std::sin(0.25 * s), 0.15 + 0.05 * std::sin(s),
                                     -0.2 + 0.05 * std::cos(0.7 * s)));
  }
  return path;
}

double Nees(const Vector6d& xi, const Matrix6d& cov) { return xi.dot(cov.ldlt().solve(xi)); }

// Multi-seed Monte Carlo against SimulatedOdometry (as its own NEES test): the odometry edge
// T_prev_this and every keyframe's T_submap_kf, compared with the exact ground truth of the
// same frames, have NEES ≈ 6 under the covariances the builder reports.
TEST(SubmapBuilder, OdometryEdgeAndKeyframeCovariancesMatchTheDriftStatistics) {
  const std::vector<Eigen::Isometry3d> path = TiltedCurve(81);  // ≈ 8.5 m, 5 submaps of 2 m
  const StereoCalibration calib = testing::MastCalibration(0.1);
  std::vector<DepthFrame> frames;  // the same exact depth for every seed
  for (size_t k = 0; k < path.size(); ++k)
    frames.push_back(testing::ExactDepthFrame(testing::Ground(), path[k], calib, static_cast<int64_t>(k) * kFrameNs));
  SubmapBuilderConfig config;
  config.max_path_m = 2.0;
  config.keyframe_translation_m = 0.45;
  SimulatedOdometryConfig drift;  // anisotropic, so that a missing frame change shows
  drift.sigma_yaw_rad_sqrt_m = 0.01;
  drift.sigma_roll_pitch_rad_sqrt_m = 0.003;
  drift.sigma_xy_m_sqrt_m = 0.03;
  drift.sigma_z_m_sqrt_m = 0.002;
  std::map<int64_t, Eigen::Isometry3d> gt;
  for (size_t k = 0; k < path.size(); ++k) gt[static_cast<int64_t>(k) * kFrameNs] = path[k];
  auto world_gt = [&gt](const Submap& s) {  // the submap frame is rigid on its origin body
    return gt.at(s.first_t_ns) * s.frames.front().T_submap_body.inverse();
  };
  const int seeds = 150;
  double edge_nees = 0.0, kf_nees = 0.0;
  int edges = 0, kfs = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    drift.seed = static_cast<uint64_t>(seed);
    SimulatedOdometry odometry(drift);
    SubmapBuilder builder(config, calib);
    std::vector<std::shared_ptr<Submap>> submaps;
    for (size_t k = 0; k < frames.size(); ++k) {
      const SubmapFrameResult r = builder.AddFrame(frames[k], odometry.Update(frames[k].t_ns, path[k]), odometry);
      ASSERT_TRUE(r.accepted) << r.reason;
      if (r.finished) submaps.push_back(r.finished);
    }
    submaps.push_back(builder.Finish());
    ASSERT_GE(submaps.size(), 4u);
    for (size_t i = 0; i < submaps.size(); ++i) {
      const Submap& s = *submaps[i];
      if (i > 0) {
        const Eigen::Isometry3d T_gt = world_gt(*submaps[i - 1]).inverse() * world_gt(s);
        edge_nees += Nees(Ominus(T_gt, s.T_prev_this.T), s.T_prev_this.cov);
        ++edges;
      }
      for (size_t j = 1; j < s.keyframes.size(); ++j) {  // the first is the origin, Σ = 0
        const Keyframe& kf = s.keyframes[j];
        const Eigen::Isometry3d T_gt = world_gt(s).inverse() * gt.at(kf.t_ns) * calib.T_body_cam;
        kf_nees += Nees(Ominus(T_gt, kf.T_submap_kf), kf.cov_submap_kf);
        ++kfs;
      }
    }
  }
  edge_nees /= edges;  // ≥ 450 samples: sd of the mean ≤ 0.16
  kf_nees /= kfs;      // correlated within a submap, sd ≈ 0.2
  RecordProperty("nees_T_prev_this", std::to_string(edge_nees));
  RecordProperty("nees_T_submap_kf", std::to_string(kf_nees));
  EXPECT_GT(edge_nees, 5.2) << "T_prev_this covariance too large";
  EXPECT_LT(edge_nees, 6.8) << "T_prev_this covariance too small";
  EXPECT_GT(kfs, 6 * seeds);
  EXPECT_GT(kf_nees, 5.2) << "cov_submap_kf too large";
  EXPECT_LT(kf_nees, 6.8) << "cov_submap_kf too small";
}

/// Odometry whose motion covariance is whatever the test says.
class FixedMotionOdometry : public Odometry {
 public:
  explicit FixedMotionOdometry(const Matrix6d& motion_cov) : motion_cov_(motion_cov) {}
  std::string Name() const override { return "fixed"; }
  void ProcessImu(const ImuSample&) override {}
  OdometryEstimate ProcessFrame(const StereoFrame& frame) override {
    OdometryEstimate e;
    e.valid = true;
    e.t_ns = last_t_ns_ = frame.t_ns;
    e.T_odom_body = testing::BodyPose(0.1 * static_cast<double>(frame.t_ns / kFrameNs), 0.0, 0.0);
    return e;
  }
  OdometryMotion MotionSince(int64_t t_from_ns) const override {
    OdometryMotion m;
    m.valid = true;
    m.t_from_ns = t_from_ns;
    m.t_to_ns = last_t_ns_;
    m.T_from_to.cov = motion_cov_;
    return m;
  }

 private:
  Matrix6d motion_cov_;
  int64_t last_t_ns_ = 0;
};

// An indefinite or non-finite covariance is an error with its reason, never clamped to PSD.
TEST(SubmapBuilder, AnIndefiniteOrNonFiniteOdometryCovarianceSkipsTheFrameWithItsReason) {
  const StereoCalibration calib = testing::MastCalibration(0.1);
  Matrix6d indefinite = Matrix6d::Identity() * 1e-4;
  indefinite(3, 3) = -1e-4;
  Matrix6d nan = Matrix6d::Identity() * 1e-4;
  nan(2, 2) = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [cov, expected] : {std::pair{indefinite, "indefinite"}, std::pair{nan, "non-finite"}}) {
    FixedMotionOdometry odometry(cov);
    SubmapBuilder builder(SubmapBuilderConfig{}, calib);
    for (int k = 0; k < 2; ++k) {
      StereoFrame frame;
      frame.t_ns = k * kFrameNs;
      const OdometryEstimate e = odometry.ProcessFrame(frame);
      const SubmapFrameResult r =
          builder.AddFrame(testing::ExactDepthFrame(testing::Ground(), e.T_odom_body, calib, e.t_ns), e, odometry);
      EXPECT_EQ(r.accepted, k == 0) << "frame " << k << ": " << r.reason;
      if (k == 1) {
        EXPECT_NE(r.reason.find("odometry motion since the submap origin"), std::string::npos) << r.reason;
        EXPECT_NE(r.reason.find(expected), std::string::npos) << r.reason;
        EXPECT_EQ(builder.current()->frames.size(), 1u) << "the bad frame must not enter the submap";
      }
    }
    OdometryEstimate absolute = odometry.ProcessFrame(StereoFrame{});  // t_ns 0 again, absolute Σ bad
    absolute.t_ns = 5 * kFrameNs;
    absolute.cov = cov;
    const SubmapFrameResult r = builder.AddFrame(
        testing::ExactDepthFrame(testing::Ground(), absolute.T_odom_body, calib, absolute.t_ns), absolute, odometry);
    EXPECT_FALSE(r.accepted);
    EXPECT_NE(r.reason.find("odometry covariance at t_ns=500000000"), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find(expected), std::string::npos) << r.reason;
  }
}

}  // namespace
}  // namespace regolith::slam
