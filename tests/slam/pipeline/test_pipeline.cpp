// slam::Pipeline on a synthetic stereo stream (a textured wall at constant disparity in front of
// the camera) along a drifting square loop: odometry-only output equals the odometry, and a
// LoopMatcher that returns the exact relative pose pulls the loop closed through the graph.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <cstdio>
#include <map>

#include "slam/frontend/simulated_odometry.h"
#include "slam/pipeline/pipeline.h"

namespace regolith::slam {
namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr double kFx = 100.0, kBaseline = 0.1;
constexpr int kDisparityPx = 8;  // wall at z = f·b/d = 1.25 m

StereoCalibration MakeCalibration() {
  StereoCalibration c;
  c.width = kWidth;
  c.height = kHeight;
  c.K << kFx, 0, kWidth / 2.0, 0, kFx, kHeight / 2.0, 0, 0, 1;
  c.baseline_m = kBaseline;
  Eigen::Matrix3d R_body_cam;  // camera z = body x (forward), camera x = −body y, camera y = −body z
  R_body_cam << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  c.T_body_cam.linear() = R_body_cam;
  c.T_body_cam.translation() = Eigen::Vector3d(0, 0, 1.0);
  return c;
}

StereoFrame MakeFrame(int64_t t_ns, int index) {
  cv::Mat wide(kHeight, kWidth + kDisparityPx, CV_8UC1);
  cv::RNG rng(1000 + index);
  rng.fill(wide, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(wide, wide, cv::Size(3, 3), 0.8);
  StereoFrame f;
  f.t_ns = t_ns;
  f.left = wide(cv::Rect(0, 0, kWidth, kHeight)).clone();
  f.right = wide(cv::Rect(kDisparityPx, 0, kWidth, kHeight)).clone();  // right(u) = left(u + d)
  return f;
}

// A 6 m square driven counter-clockwise, then its first side again, 0.25 m per frame.
std::vector<Eigen::Isometry3d> SquareLoop() {
  std::vector<Eigen::Isometry3d> poses;
  const double side = 6.0, step = 0.25;
  for (int s = 0; s < 4; ++s) {
    const double yaw = s * M_PI / 2;
    const Eigen::Vector2d dir(std::cos(yaw), std::sin(yaw));
    Eigen::Vector2d corner = Eigen::Vector2d::Zero();
    for (int k = 0; k < s; ++k) corner += side * Eigen::Vector2d(std::cos(k * M_PI / 2), std::sin(k * M_PI / 2));
    for (int i = 0; i < int(side / step); ++i) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T.translation().head<2>() = corner + i * step * dir;
      poses.push_back(T);
    }
  }
  for (int i = 0; i <= 12; ++i) {  // drive the first side again: the revisit
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation().x() = i * step;
    poses.push_back(T);
  }
  return poses;
}

/// Returns the exact T_query_match from ground truth: what a perfect matcher would measure.
class GroundTruthMatcher : public LoopMatcher {
 public:
  explicit GroundTruthMatcher(const std::map<int64_t, Eigen::Isometry3d>* gt) : gt_(gt) {}
  std::string Modality() const override { return "gt"; }
  MatchResult Match(const Submap& query, const Submap& match, const UncertainPose&) override {
    MatchResult r;
    r.accepted = true;
    r.modality = "gt";
    r.T_query_match = WorldFromSubmap(query).inverse() * WorldFromSubmap(match);
    r.cov = Matrix6d::Identity() * 1e-4;
    return r;
  }
  Eigen::Isometry3d WorldFromSubmap(const Submap& s) const {
    return gt_->at(s.frames.front().t_ns) * s.frames.front().T_submap_body.inverse();
  }

 private:
  const std::map<int64_t, Eigen::Isometry3d>* gt_;
};

struct LoopRun {
  std::unique_ptr<Pipeline> pipeline;
  std::map<int64_t, Eigen::Isometry3d> gt;
  std::vector<OdometryEstimate> odometry;
};

LoopRun RunLoop(bool with_matcher) {
  LoopRun run;
  SimulatedOdometryConfig drift;
  drift.seed = 3;
  drift.sigma_yaw_rad_sqrt_m = 0.01;
  auto odometry = std::make_unique<SimulatedOdometry>(drift);
  const auto poses = SquareLoop();
  for (size_t i = 0; i < poses.size(); ++i) {
    run.gt[int64_t(i) * 100000000] = poses[i];
    odometry->AddGroundTruth(int64_t(i) * 100000000, poses[i]);
  }
  PipelineConfig config;
  config.submap.max_path_m = 3.0;
  std::vector<std::unique_ptr<LoopMatcher>> matchers;
  if (with_matcher) matchers.push_back(std::make_unique<GroundTruthMatcher>(&run.gt));
  run.pipeline = std::make_unique<Pipeline>(config, MakeCalibration(), std::move(odometry), std::move(matchers));
  for (size_t i = 0; i < poses.size(); ++i) {
    const FrameResult r = run.pipeline->ProcessStereoFrame(MakeFrame(int64_t(i) * 100000000, int(i)));
    EXPECT_TRUE(r.accepted) << "frame " << i << ": " << r.reason;
    run.odometry.push_back(r.odometry);
  }
  run.pipeline->Finish();
  return run;
}

double EndErrorM(const LoopRun& run, const std::vector<TimedPose>& trajectory) {
  const auto& last = trajectory.back();
  return (last.T_world_body.translation() - run.gt.at(last.t_ns).translation()).norm();
}

TEST(Pipeline, WithoutMatchersTheTrajectoryIsTheOdometryAndSubmapsFollowPathLength) {
  const LoopRun run = RunLoop(false);
  const auto trajectory = run.pipeline->Trajectory();
  ASSERT_EQ(trajectory.size(), run.odometry.size());
  for (size_t i = 0; i < trajectory.size(); ++i) {
    EXPECT_TRUE(trajectory[i].T_world_body.isApprox(run.odometry[i].T_odom_body, 1e-9)) << "frame " << i;
  }
  const double path_m = 4 * 6.0 + 3.0;  // ~27 m at 3 m per submap
  EXPECT_NEAR(double(run.pipeline->submaps().size()), path_m / 3.0, 1.5);
  EXPECT_FALSE(run.pipeline->constraints().empty()) << "the revisit of the first side must be a candidate";
  for (const auto& c : run.pipeline->constraints()) {
    EXPECT_FALSE(c.accepted);
    EXPECT_EQ(c.modality, "none");
    EXPECT_GE(c.query_id - c.match_id, run.pipeline->config().candidates.min_separation);
  }
}

// The graph the pipeline built from odometry alone is at its optimum: re-optimizing a copy must
// not move any node (a wrong residual, edge direction or covariance would).
TEST(Pipeline, TheOdometryOnlyGraphIsAtItsOptimum) {
  const LoopRun run = RunLoop(false);
  const PoseGraph& built = run.pipeline->graph();
  PoseGraph copy(built.config());
  for (int64_t id : built.NodeIds()) copy.AddNode(id, built.Kind(id), built.Pose(id));
  for (const auto& e : built.Edges()) copy.AddEdge(e.from, e.to, e.kind, e.T_from_to, e.cov);
  ASSERT_GE(built.NodeIds().size(), 5u);
  const OptimizeSummary summary = copy.Optimize();
  EXPECT_TRUE(summary.converged) << summary.reason;
  for (int64_t id : built.NodeIds()) {
    const Eigen::Isometry3d d = built.Pose(id).inverse() * copy.Pose(id);
    EXPECT_LT(d.translation().norm(), 1e-6) << "node " << id;
    EXPECT_LT(Eigen::AngleAxisd(d.rotation()).angle(), 1e-6) << "node " << id;
  }
}

/// Accepts with a broken covariance: the pipeline must reject it, not abort or corrupt the graph.
class BrokenMatcher : public LoopMatcher {
 public:
  std::string Modality() const override { return "broken"; }
  MatchResult Match(const Submap&, const Submap&, const UncertainPose& prior) override {
    MatchResult r;
    r.accepted = true;
    r.T_query_match = prior.T;  // cov left at its NaN default
    return r;
  }
};

TEST(Pipeline, AnInvalidMatcherResultIsRecordedAsRejected) {
  SimulatedOdometryConfig drift;
  auto odometry = std::make_unique<SimulatedOdometry>(drift);
  const auto poses = SquareLoop();
  for (size_t i = 0; i < poses.size(); ++i) odometry->AddGroundTruth(int64_t(i) * 100000000, poses[i]);
  PipelineConfig config;
  config.submap.max_path_m = 3.0;
  std::vector<std::unique_ptr<LoopMatcher>> matchers;
  matchers.push_back(std::make_unique<BrokenMatcher>());
  Pipeline pipeline(config, MakeCalibration(), std::move(odometry), std::move(matchers));
  for (size_t i = 0; i < poses.size(); ++i) pipeline.ProcessStereoFrame(MakeFrame(int64_t(i) * 100000000, int(i)));
  pipeline.Finish();
  ASSERT_FALSE(pipeline.constraints().empty());
  for (const auto& c : pipeline.constraints()) {
    EXPECT_FALSE(c.accepted);
    EXPECT_NE(c.reason.find("covariance"), std::string::npos) << c.reason;
  }
}

TEST(Pipeline, AFrameOfTheWrongSizeIsSkippedWithItsReason) {
  auto odometry = std::make_unique<SimulatedOdometry>(SimulatedOdometryConfig{});
  odometry->AddGroundTruth(0, Eigen::Isometry3d::Identity());
  Pipeline pipeline(PipelineConfig{}, MakeCalibration(), std::move(odometry));
  StereoFrame frame = MakeFrame(0, 0);
  cv::resize(frame.left, frame.left, cv::Size(kWidth / 2, kHeight / 2));
  const FrameResult r = pipeline.ProcessStereoFrame(frame);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("left image is 80x60, the calibration says 160x120"), std::string::npos) << r.reason;
  StereoFrame empty;
  EXPECT_NE(pipeline.ProcessStereoFrame(empty).reason.find("empty"), std::string::npos);
}

TEST(Pipeline, ExactLoopConstraintsPullTheDriftedLoopClosed) {
  const LoopRun odometry_only = RunLoop(false);
  const LoopRun closed = RunLoop(true);
  const double before = EndErrorM(odometry_only, odometry_only.pipeline->Trajectory());
  const double after = EndErrorM(closed, closed.pipeline->Trajectory());
  int accepted = 0;
  for (const auto& c : closed.pipeline->constraints()) accepted += c.accepted ? 1 : 0;
  std::printf("[ measured ] end error %.3f m odometry only, %.3f m with %d exact loop constraints\n", before, after,
              accepted);
  ASSERT_GE(accepted, 1);
  EXPECT_GT(before, 0.1) << "the drift must be visible for the test to mean something";
  EXPECT_LT(after, 0.3 * before) << "before " << before << " m, after " << after << " m";
}

}  // namespace
}  // namespace regolith::slam
