// slam::Pipeline on a synthetic stereo stream (a textured wall at constant disparity in front of
// the camera) along a drifting square loop: odometry-only output equals the odometry, and a
// LoopMatcher that returns the exact relative pose pulls the loop closed through the graph.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <cstdio>
#include <map>
#include <random>

#include "slam/frontend/simulated_odometry.h"
#include "slam/pipeline/matcher_factory.h"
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

/// Returns T_query_match from ground truth: exact, or with noise drawn from its covariance
/// (seeded per pair), and remembers the prior the pipeline gave it.
class GroundTruthMatcher : public LoopMatcher {
 public:
  explicit GroundTruthMatcher(const std::map<int64_t, Eigen::Isometry3d>* gt, uint64_t noise_seed = 0)
      : gt_(gt), noise_seed_(noise_seed) {}
  std::string Modality() const override { return "gt"; }
  MatchResult Match(const Submap& query, const Submap& match, const UncertainPose& prior) override {
    MatchResult r;
    r.accepted = true;
    r.modality = "gt";
    r.T_query_match = WorldFromSubmap(query).inverse() * WorldFromSubmap(match);
    r.cov = Matrix6d::Identity() * 1e-4;
    if (noise_seed_ != 0) {
      std::mt19937_64 rng(noise_seed_ * 1000003 + query.id * 1009 + match.id);
      std::normal_distribution<double> n(0.0, 1e-2);
      Vector6d xi;
      for (int k = 0; k < 6; ++k) xi(k) = n(rng);
      r.T_query_match = r.T_query_match * ExpSE3(xi);
    }
    priors.push_back(prior);
    measured.push_back({r.T_query_match, r.cov});
    return r;
  }
  std::vector<UncertainPose> priors, measured;  ///< per call, in order
  Eigen::Isometry3d WorldFromSubmap(const Submap& s) const {
    return gt_->at(s.frames.front().t_ns) * s.frames.front().T_submap_body.inverse();
  }

 private:
  const std::map<int64_t, Eigen::Isometry3d>* gt_;
  uint64_t noise_seed_ = 0;
};

struct LoopRun {
  std::unique_ptr<Pipeline> pipeline;
  std::map<int64_t, Eigen::Isometry3d> gt;
  std::vector<OdometryEstimate> odometry;
  GroundTruthMatcher* matcher = nullptr;  ///< owned by the pipeline
};

/// seed: of the odometry drift; noisy: the matcher adds noise from its covariance and loops
/// are quadratic (Cauchy scale 1000), so that least-squares statistics apply.
LoopRun RunLoop(bool with_matcher, uint64_t seed = 3, bool noisy = false) {
  LoopRun run;
  SimulatedOdometryConfig drift;
  drift.seed = seed;
  drift.sigma_yaw_rad_sqrt_m = 0.01;
  auto odometry = std::make_unique<SimulatedOdometry>(drift);
  const auto poses = SquareLoop();
  for (size_t i = 0; i < poses.size(); ++i) {
    run.gt[int64_t(i) * 100000000] = poses[i];
    odometry->AddGroundTruth(int64_t(i) * 100000000, poses[i]);
  }
  PipelineConfig config;
  config.submap.max_path_m = 3.0;
  config.submap.min_voxel_frames = 1;  // the synthetic wall moves with the camera: every voxel is seen once
  if (noisy) config.graph.cauchy_scale = 1e3;
  std::vector<std::unique_ptr<LoopMatcher>> matchers;
  if (with_matcher) {
    auto matcher = std::make_unique<GroundTruthMatcher>(&run.gt, noisy ? seed : 0);
    run.matcher = matcher.get();
    matchers.push_back(std::move(matcher));
  }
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

/// A copy of a graph (the pipeline's is const), nodes optionally perturbed (not the gauge node).
std::unique_ptr<PoseGraph> CopyGraph(const PoseGraph& built, double rot_sigma = 0.0, double trans_sigma = 0.0) {
  auto copy = std::make_unique<PoseGraph>(built.config());
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int64_t id : built.NodeIds()) {
    Vector6d xi;
    for (int k = 0; k < 6; ++k) xi(k) = (k < 3 ? rot_sigma : trans_sigma) * n(rng);
    copy->AddNode(id, built.Kind(id), id == built.FixedNode() ? built.Pose(id) : Oplus(built.Pose(id), xi));
  }
  for (const auto& e : built.Edges()) copy->AddEdge(e.from, e.to, e.kind, e.T_from_to, e.cov);
  return copy;
}

// The graph the pipeline built, loops included, is its optimum: from a start perturbed by
// ≈ 3° and 0.3 m per node, the optimizer must come back to it.
TEST(Pipeline, TheLoopClosedGraphIsRecoveredFromAPerturbedStart) {
  const LoopRun run = RunLoop(true);
  const PoseGraph& built = run.pipeline->graph();
  ASSERT_GE(built.NodeIds().size(), 5u);
  int loops = 0;
  for (const auto& e : built.Edges()) loops += IsLoop(e.kind);
  ASSERT_GE(loops, 1);
  auto copy = CopyGraph(built, 0.05, 0.3);
  const OptimizeSummary summary = copy->Optimize();
  EXPECT_TRUE(summary.converged) << summary.reason;
  EXPECT_GT(summary.initial_cost, 100.0 * summary.final_cost) << "the start must be far from the optimum";
  for (int64_t id : built.NodeIds()) EXPECT_LT(Ominus(copy->Pose(id), built.Pose(id)).norm(), 1e-4) << "node " << id;
}

// Odometry edges carry T_prev_this.cov plus one floor per block, each in its unit.
TEST(Pipeline, OdometryEdgesAddTheRotationAndTranslationFloorsToTheirOwnBlocks) {
  auto odometry = std::make_unique<SimulatedOdometry>(SimulatedOdometryConfig{});
  const auto poses = SquareLoop();
  for (size_t i = 0; i < poses.size(); ++i) odometry->AddGroundTruth(int64_t(i) * 100000000, poses[i]);
  PipelineConfig config;
  config.submap.max_path_m = 3.0;
  config.submap.min_voxel_frames = 1;
  config.odometry_rotation_sigma_floor_rad = 0.01;
  config.odometry_translation_sigma_floor_m = 0.2;
  Pipeline pipeline(config, MakeCalibration(), std::move(odometry));
  for (size_t i = 0; i < 40; ++i) pipeline.ProcessStereoFrame(MakeFrame(int64_t(i) * 100000000, int(i)));
  pipeline.Finish();
  ASSERT_GE(pipeline.submaps().size(), 3u);
  for (const auto& e : pipeline.graph().Edges()) {
    ASSERT_EQ(e.kind, EdgeKind::kOdometry);
    const Matrix6d floor = e.cov - pipeline.submaps().at(e.to)->T_prev_this.cov;
    Vector6d expected;
    expected << Eigen::Vector3d::Constant(0.01 * 0.01), Eigen::Vector3d::Constant(0.2 * 0.2);
    EXPECT_LT((floor - Matrix6d(expected.asDiagonal())).norm(), 1e-12) << "edge " << e.from << "→" << e.to << "\n" << floor;
  }
}

// Over 15 drift seeds, with a matcher whose noise is drawn from the covariance it reports:
//  * the first loop's innovation against the prior the pipeline gave the matcher (odometry
//    edges from SubmapBuilder + floors, relative covariance from the graph) has χ² ~ χ²(6);
//  * after the run, every submap pose relative to the first has NEES ~ χ²(6) under the graph's
//    marginal covariance. A wrong odometry, loop or relative covariance moves these means.
TEST(Pipeline, LoopChiSquareAndNeesAfterTheLoopFollowTheirDistributions) {
  const int seeds = 15;
  double chi2 = 0.0, nees = 0.0;
  int nees_count = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const LoopRun run = RunLoop(true, static_cast<uint64_t>(seed), /*noisy=*/true);
    ASSERT_FALSE(run.matcher->priors.empty()) << "seed " << seed << ": no loop";
    const UncertainPose& prior = run.matcher->priors.front();
    const UncertainPose& z = run.matcher->measured.front();
    const Vector6d nu = Ominus(z.T, prior.T);
    chi2 += nu.dot((prior.cov + z.cov).ldlt().solve(nu)) / seeds;
    const auto& submaps = run.pipeline->submaps();
    auto graph = CopyGraph(run.pipeline->graph());
    std::vector<int64_t> ids;
    for (size_t k = 1; k < submaps.size(); ++k) ids.push_back(static_cast<int64_t>(k));
    const RelativeCovariances rel = graph->ComputeRelativeCovariancesCeres(0, ids);
    ASSERT_TRUE(rel.ok) << rel.reason;
    const Eigen::Isometry3d T_world_0 = run.matcher->WorldFromSubmap(*submaps[0]);
    for (int64_t k : ids) {
      const Eigen::Isometry3d T_gt = T_world_0.inverse() * run.matcher->WorldFromSubmap(*submaps[k]);
      const Vector6d xi = Ominus(T_gt, rel.T_ref_node.at(k).T);
      nees += xi.dot(rel.T_ref_node.at(k).cov.ldlt().solve(xi));
      ++nees_count;
    }
  }
  nees /= nees_count;
  std::printf("[ measured ] first-loop innovation chi2 mean %.2f, NEES after the loop %.2f (%d poses), E = 6\n", chi2,
              nees, nees_count);
  EXPECT_NEAR(chi2, 6.0, 2.5) << "15 samples of χ²(6): sd of the mean 0.9";
  EXPECT_NEAR(nees, 6.0, 2.0) << "correlated within a run";
}

/// Accepts with a broken covariance: the pipeline must reject it, not abort or corrupt the graph.
class BrokenMatcher : public LoopMatcher {
 public:
  std::string Modality() const override { return "broken"; }
  MatchResult Match(const Submap&, const Submap&, const UncertainPose& prior) override {
    MatchResult r;
    r.accepted = true;
    r.T_query_match = prior.T;  // cov left at its NaN default
    r.details = "broken=1";
    return r;
  }
};

TEST(Pipeline, MatchersThatDisagreeWithTheStrategyAreRefused) {
  PipelineConfig config;
  config.matching = MatchingStrategy::k3d;
  try {
    Pipeline(config, MakeCalibration(), std::make_unique<SimulatedOdometry>(SimulatedOdometryConfig{}), {});
    FAIL() << "no 3d matcher given for matching: 3d";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "BackEnd: the matchers {} disagree with matching: 3d (which runs {3d})");
  }
  std::vector<std::unique_ptr<LoopMatcher>> custom;
  custom.push_back(std::make_unique<BrokenMatcher>());
  config.matching = MatchingStrategy::kNone;
  EXPECT_NO_THROW(Pipeline(config, MakeCalibration(), std::make_unique<SimulatedOdometry>(SimulatedOdometryConfig{}),
                           std::move(custom)))
      << "a custom modality beside the strategy's (none) is allowed";
}

TEST(Pipeline, AnInvalidMatcherResultIsRecordedAsRejected) {
  SimulatedOdometryConfig drift;
  auto odometry = std::make_unique<SimulatedOdometry>(drift);
  const auto poses = SquareLoop();
  for (size_t i = 0; i < poses.size(); ++i) odometry->AddGroundTruth(int64_t(i) * 100000000, poses[i]);
  PipelineConfig config;
  config.submap.max_path_m = 3.0;
  config.submap.min_voxel_frames = 1;  // the synthetic wall moves with the camera: every voxel is seen once
  std::vector<std::unique_ptr<LoopMatcher>> matchers;
  matchers.push_back(std::make_unique<BrokenMatcher>());
  Pipeline pipeline(config, MakeCalibration(), std::move(odometry), std::move(matchers));
  for (size_t i = 0; i < poses.size(); ++i) pipeline.ProcessStereoFrame(MakeFrame(int64_t(i) * 100000000, int(i)));
  pipeline.Finish();
  ASSERT_FALSE(pipeline.constraints().empty());
  for (const auto& c : pipeline.constraints()) {
    EXPECT_FALSE(c.accepted);
    EXPECT_NE(c.reason.find("covariance"), std::string::npos) << c.reason;
    EXPECT_EQ(c.details, "broken=1") << "the matcher's figures reach the record (constraints.csv)";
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

// `regolith run`'s structure: one FrontEnd feeding several BackEnds (one per strategy) gives each
// exactly what a separate Pipeline with that strategy gives.
TEST(Pipeline, OneFrontEndFeedsSeveralBackEndsExactlyLikeSeparatePipelines) {
  const LoopRun with_loops = RunLoop(true);
  const LoopRun odometry_only = RunLoop(false);
  SimulatedOdometryConfig drift;
  drift.seed = 3;
  drift.sigma_yaw_rad_sqrt_m = 0.01;
  auto odometry = std::make_unique<SimulatedOdometry>(drift);
  const auto poses = SquareLoop();
  std::map<int64_t, Eigen::Isometry3d> gt;
  for (size_t i = 0; i < poses.size(); ++i) {
    gt[int64_t(i) * 100000000] = poses[i];
    odometry->AddGroundTruth(int64_t(i) * 100000000, poses[i]);
  }
  PipelineConfig config;
  config.submap.max_path_m = 3.0;
  config.submap.min_voxel_frames = 1;  // the synthetic wall moves with the camera: every voxel is seen once
  FrontEnd front_end(config, MakeCalibration(), std::move(odometry));
  std::vector<std::unique_ptr<LoopMatcher>> matchers;
  matchers.push_back(std::make_unique<GroundTruthMatcher>(&gt));
  BackEnd loops(config, std::move(matchers));
  BackEnd none(config, {});
  auto feed = [&](const SubmapPtr& s) {
    loops.AddSubmap(s);
    none.AddSubmap(s);
  };
  for (size_t i = 0; i < poses.size(); ++i) {
    SubmapPtr closed;
    front_end.ProcessStereoFrame(MakeFrame(int64_t(i) * 100000000, int(i)), &closed);
    if (closed) feed(closed);
  }
  if (SubmapPtr last = front_end.Finish()) feed(last);
  for (const auto& [back_end, pipeline] : {std::pair<const BackEnd*, const Pipeline*>{&loops, with_loops.pipeline.get()},
                                           {&none, odometry_only.pipeline.get()}}) {
    const auto a = back_end->Trajectory(), b = pipeline->Trajectory();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].t_ns, b[i].t_ns);
      EXPECT_TRUE(a[i].T_world_body.isApprox(b[i].T_world_body, 1e-12)) << "frame " << i;
    }
    EXPECT_EQ(back_end->constraints().size(), pipeline->constraints().size());
  }
  EXPECT_NE(loops.SubmapPose(int(loops.submaps().size()) - 1).translation().x(),
            none.SubmapPose(int(none.submaps().size()) - 1).translation().x())
      << "the two back ends must be independent: loops move the graph, odometry-only does not";
}

TEST(MatcherFactory, NoneHasNoMatchersAndAnUnknownModalityIsANamedError) {
  PipelineConfig config;
  config.matching = MatchingStrategy::kNone;
  EXPECT_TRUE(MakeMatchers(config).empty());
  EXPECT_EQ(StrategyModalities(MatchingStrategy::kBoth), (std::vector<std::string>{"3d", "kf"}));
  MatcherCaches caches;
  try {
    MakeMatcher("magic", config, &caches);
    FAIL() << "an unknown modality must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'magic'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(caches.Get<int>("x").get(), caches.Get<int>("x").get()) << "one cache per name, shared";
}

}  // namespace
}  // namespace regolith::slam
