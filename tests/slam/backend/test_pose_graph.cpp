// PoseGraph: loop closure on a drifting square, robustness to a wrong loop, edge residuals
// and disabling, marginal covariances against first-order composition.
#include "slam/backend/pose_graph.h"

#include "tests/slam/backend/synthetic_graph.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <random>

namespace regolith::slam {
namespace {

using testing::FillGraph;
using testing::LoopCovariance;
using testing::MakeSquareLaps;

constexpr int kPerSide = 10;
constexpr int kLoopNode = 4 * kPerSide;  // back at the start
constexpr double kSide = 10.0;          // [m]
constexpr double kYawSigma = 0.03;      // [rad/step], ≈ 11° (1σ) of yaw drift over the lap

double PositionError(const PoseGraph& g, const testing::SquareLaps& laps, int i) {
  return (g.Pose(i).translation() - laps.T_world_gt[i].translation()).norm();
}

double PositionRmse(const PoseGraph& g, const testing::SquareLaps& laps) {
  double sum = 0.0;
  for (size_t i = 0; i < laps.T_world_gt.size(); ++i) sum += std::pow(PositionError(g, laps, i), 2);
  return std::sqrt(sum / laps.T_world_gt.size());
}

double MaxDisplacement(const PoseGraph& g, const std::vector<Eigen::Isometry3d>& before) {
  double max_d = 0.0;
  for (size_t i = 0; i < before.size(); ++i)
    max_d = std::max(max_d, (g.Pose(i).translation() - before[i].translation()).norm());
  return max_d;
}

std::vector<Eigen::Isometry3d> Poses(const PoseGraph& g) {
  std::vector<Eigen::Isometry3d> out;
  for (int64_t id : g.NodeIds()) out.push_back(g.Pose(id));
  return out;
}

class SquareLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    laps_ = MakeSquareLaps(kLoopNode + 1, kPerSide, kSide, kYawSigma, /*seed=*/2024);
    FillGraph(laps_, &graph_);
  }
  int AddTrueLoop(int from, int to) {
    const Eigen::Isometry3d T = laps_.T_world_gt[from].inverse() * laps_.T_world_gt[to];
    return graph_.AddEdge(from, to, EdgeKind::kLoopSubmap, T, LoopCovariance());
  }
  testing::SquareLaps laps_;
  PoseGraph graph_;
};

// Not at the optimum from the start: every node but the fixed one starts perturbed by ≈ 3° and
// 0.3 m, and the odometry-only graph must converge back to the odometry.
TEST_F(SquareLoop, PerturbedInitialGuessConvergesBackToTheOdometry) {
  PoseGraph perturbed;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i <= kLoopNode; ++i) {
    Vector6d xi;
    for (int k = 0; k < 6; ++k) xi(k) = (k < 3 ? 0.05 : 0.3) * n(rng);
    perturbed.AddNode(i, NodeKind::kSubmap, i == 0 ? laps_.T_world_odom[0] : Oplus(laps_.T_world_odom[i], xi));
  }
  for (int i = 0; i < kLoopNode; ++i)
    perturbed.AddEdge(i, i + 1, EdgeKind::kOdometry, laps_.T_i_next[i], laps_.odom_cov);
  const OptimizeSummary s = perturbed.Optimize();
  ASSERT_TRUE(s.converged) << s.reason;
  EXPECT_GT(s.initial_cost, 1e3) << "the start must be far from the optimum";
  EXPECT_EQ(perturbed.FixedNode(), 0);
  EXPECT_TRUE(perturbed.Pose(0).isApprox(laps_.T_world_odom[0], 1e-15)) << "the gauge node moved";
  for (int i = 0; i <= kLoopNode; ++i)
    EXPECT_LT(Ominus(perturbed.Pose(i), laps_.T_world_odom[i]).norm(), 1e-5) << "node " << i;
}

// Over 200 seeds of odometry and loop noise (both drawn from the covariances the edges carry):
//  * before optimizing, the loop's innovation against the graph's prediction has
//    χ² = νᵀ(Σ_loop + Σ_rel)⁻¹ν ~ χ²(6);
//  * after, the total cost 2·F ~ χ²(6) (one loop: 6 redundant degrees of freedom);
//  * the relative poses T_0_k have NEES ~ χ²(6) under the graph's marginal covariance.
// A wrong odometry or loop covariance, Jacobian or relative covariance moves these means.
TEST(PoseGraphStatistics, LoopChiSquareAndNeesAfterALoopFollowTheirDistributions) {
  const int seeds = 200;
  double chi2_pre = 0.0, chi2_post = 0.0;
  std::map<int, double> nees;
  PoseGraphConfig config;
  config.cauchy_scale = 1e3;  // quadratic for these residuals: the statistics of least squares
  for (int seed = 0; seed < seeds; ++seed) {
    const testing::SquareLaps laps = MakeSquareLaps(kLoopNode + 1, kPerSide, kSide, kYawSigma, 1000 + seed);
    PoseGraph graph(config);
    FillGraph(laps, &graph);
    const Eigen::Isometry3d z = testing::NoisyLoop(laps, kLoopNode, 0, 5000 + seed);
    const RelativeCovariances prior = graph.ComputeRelativeCovariances(kLoopNode, {0});
    ASSERT_TRUE(prior.ok) << prior.reason;
    const Vector6d nu = Ominus(z, prior.T_ref_node.at(0).T);
    chi2_pre += nu.dot((prior.T_ref_node.at(0).cov + testing::LoopCovariance()).ldlt().solve(nu)) / seeds;
    graph.AddEdge(kLoopNode, 0, EdgeKind::kLoopSubmap, z, testing::LoopCovariance());
    const OptimizeSummary s = graph.Optimize();
    ASSERT_TRUE(s.converged) << s.reason;
    chi2_post += 2.0 * s.final_cost / seeds;
    const std::vector<int64_t> ids = {10, 20, 30, kLoopNode};
    const RelativeCovariances rel = graph.ComputeRelativeCovariances(0, ids);
    ASSERT_TRUE(rel.ok) << rel.reason;
    for (int64_t k : ids) {
      const Vector6d xi = Ominus(laps.T_world_gt[0].inverse() * laps.T_world_gt[k], rel.T_ref_node.at(k).T);
      nees[k] += xi.dot(rel.T_ref_node.at(k).cov.ldlt().solve(xi)) / seeds;
    }
  }
  // E = 6, sd of the mean of 200 χ²(6) = 0.24.
  RecordProperty("loop_chi2_before", std::to_string(chi2_pre));
  RecordProperty("loop_chi2_after", std::to_string(chi2_post));
  EXPECT_NEAR(chi2_pre, 6.0, 0.9) << "innovation χ² of the loop";
  EXPECT_NEAR(chi2_post, 6.0, 0.9) << "total χ² after the loop";
  for (const auto& [k, v] : nees) {
    RecordProperty("nees_after_loop_node_" + std::to_string(k), std::to_string(v));
    EXPECT_NEAR(v, 6.0, 0.9) << "NEES of T_0_" << k << " after the loop";
  }
}

// Relative covariances without ceres::Covariance: exact chain composition where no loop lies
// in between, and the local marginal across loops, both against the full marginal.
TEST(PoseGraphRelativeCovariances, ChainCompositionIsExactAndTheLocalMarginalIsCloseAndConservative) {
  const int lap = 4 * kPerSide;
  const testing::SquareLaps laps = MakeSquareLaps(3 * lap + 15, kPerSide, kSide, kYawSigma, 31);
  PoseGraph graph;
  FillGraph(laps, &graph);
  for (int i = lap; i <= 2 * lap; i += 10)  // loops of the second lap to the first
    graph.AddEdge(i, i % lap, EdgeKind::kLoopSubmap, testing::NoisyLoop(laps, i, i % lap, i), testing::LoopCovariance());
  ASSERT_TRUE(graph.Optimize().converged);
  const int64_t ref = 3 * lap + 14;  // a third lap with no loop yet
  const std::vector<int64_t> after = {2 * lap, 2 * lap + 5, 3 * lap, 3 * lap + 12};
  const RelativeCovariances fast = graph.ComputeRelativeCovariances(ref, after);
  const RelativeCovariances full = graph.ComputeRelativeCovariancesCeres(ref, after);
  ASSERT_TRUE(fast.ok && full.ok) << fast.reason << full.reason;
  EXPECT_EQ(fast.method, "chain");
  for (int64_t id : after) {
    const Matrix6d& a = fast.T_ref_node.at(id).cov;
    const Matrix6d& b = full.T_ref_node.at(id).cov;
    EXPECT_LT((a - b).norm(), 1e-6 * b.norm()) << "node " << id << "\nchain\n" << a << "\nceres\n" << b;
    EXPECT_TRUE(fast.T_ref_node.at(id).T.isApprox(full.T_ref_node.at(id).T, 1e-12));
  }
  const std::vector<int64_t> across = {1, 15, lap + 3, 2 * lap - 2};  // loops lie in between
  const RelativeCovariances local = graph.ComputeRelativeCovariances(ref, across);
  const RelativeCovariances exact = graph.ComputeRelativeCovariancesCeres(ref, across);
  ASSERT_TRUE(local.ok && exact.ok) << local.reason << exact.reason;
  EXPECT_EQ(local.method, "local");
  for (int64_t id : across) {
    const Matrix6d& a = local.T_ref_node.at(id).cov;
    const Matrix6d& b = exact.T_ref_node.at(id).cov;
    const Matrix6d Linv = b.llt().matrixL().solve(Matrix6d::Identity());
    const Eigen::SelfAdjointEigenSolver<Matrix6d> es(Linv * a * Linv.transpose());  // eigenvalues of Σ_b⁻¹Σ_a
    RecordProperty("local_marginal_eigen_ratio_node_" + std::to_string(id),
                   std::to_string(es.eigenvalues().minCoeff()) + " .. " + std::to_string(es.eigenvalues().maxCoeff()));
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.97) << "node " << id << ": the local marginal under-estimates";
    EXPECT_LT(es.eigenvalues().maxCoeff(), 1.10) << "node " << id << ": the local marginal is far too large";
  }
}

TEST_F(SquareLoop, OneCorrectLoopRemovesNinetyPercentOfEndError) {
  const double end_before = PositionError(graph_, laps_, kLoopNode);
  const double rmse_before = PositionRmse(graph_, laps_);
  ASSERT_GT(end_before, 0.5) << "the synthetic odometry should drift";
  AddTrueLoop(kLoopNode, 0);
  const OptimizeSummary s = graph_.Optimize();
  ASSERT_TRUE(s.converged) << s.reason;
  const double end_after = PositionError(graph_, laps_, kLoopNode);
  const double rmse_after = PositionRmse(graph_, laps_);
  RecordProperty("end_error_m", std::to_string(end_before) + " -> " + std::to_string(end_after));
  RecordProperty("rmse_m", std::to_string(rmse_before) + " -> " + std::to_string(rmse_after));
  EXPECT_LT(end_after, 0.1 * end_before) << "end error " << end_before << " → " << end_after << " m";
  EXPECT_LT(rmse_after, 0.5 * rmse_before) << "RMSE " << rmse_before << " → " << rmse_after << " m";
}

TEST_F(SquareLoop, LoopBetweenKeyframesClosesTheSubmapLoop) {
  // Matched keyframes become nodes tied to their submaps (keyframe-in-submap edges); the loop
  // is between the keyframes, as MatchKF produces it.
  const double end_before = PositionError(graph_, laps_, kLoopNode);
  Eigen::Isometry3d T_s_k0 = Eigen::Isometry3d::Identity(), T_s_k1 = Eigen::Isometry3d::Identity();
  T_s_k0.translation() = Eigen::Vector3d(0.8, 0.1, 1.0);
  T_s_k1.translation() = Eigen::Vector3d(0.3, -0.2, 1.0);
  T_s_k1.linear() = ExpSO3(Vector3d(0.0, 0.1, 0.4));
  Matrix6d kf_cov = Matrix6d::Identity() * 1e-6;
  graph_.AddNode(1000, NodeKind::kKeyframe, graph_.Pose(0) * T_s_k0);
  graph_.AddNode(1040, NodeKind::kKeyframe, graph_.Pose(kLoopNode) * T_s_k1);
  graph_.AddEdge(0, 1000, EdgeKind::kKeyframeInSubmap, T_s_k0, kf_cov);
  graph_.AddEdge(kLoopNode, 1040, EdgeKind::kKeyframeInSubmap, T_s_k1, kf_cov);
  const Eigen::Isometry3d T_k1_k0 =
      (laps_.T_world_gt[kLoopNode] * T_s_k1).inverse() * (laps_.T_world_gt[0] * T_s_k0);
  graph_.AddEdge(1040, 1000, EdgeKind::kLoopKeyframe, T_k1_k0, LoopCovariance());
  ASSERT_TRUE(graph_.Optimize().converged);
  EXPECT_EQ(graph_.Kind(1040), NodeKind::kKeyframe);
  const double end_after = PositionError(graph_, laps_, kLoopNode);
  EXPECT_LT(end_after, 0.1 * end_before) << "end error " << end_before << " → " << end_after << " m";
  const Eigen::Isometry3d T_s_k1_est = graph_.Pose(kLoopNode).inverse() * graph_.Pose(1040);
  EXPECT_LT(Ominus(T_s_k1_est, T_s_k1).norm(), 1e-2) << "keyframe stays in its submap";
}

TEST_F(SquareLoop, WarmStartFromTheOptimumStaysThere) {
  AddTrueLoop(kLoopNode, 0);
  graph_.Optimize();
  const std::vector<Eigen::Isometry3d> before = Poses(graph_);
  const OptimizeSummary again = graph_.Optimize();
  EXPECT_LE(again.iterations, 1) << again.reason;
  EXPECT_LT(MaxDisplacement(graph_, before), 1e-6);
}

TEST_F(SquareLoop, GrossWrongLoopUnderCauchyMovesNodesLittle) {
  AddTrueLoop(kLoopNode, 0);
  graph_.Optimize();
  const std::vector<Eigen::Isometry3d> before = Poses(graph_);
  // Claims opposite corners (≈14 m apart) coincide, with a 3 cm sigma: ≈ 470σ wrong.
  const int wrong = graph_.AddEdge(kPerSide, 3 * kPerSide, EdgeKind::kLoopSubmap,
                                   Eigen::Isometry3d::Identity(), LoopCovariance());
  ASSERT_TRUE(graph_.Optimize().converged);
  RecordProperty("wrong_loop_max_displacement_m", std::to_string(MaxDisplacement(graph_, before)));
  EXPECT_LT(MaxDisplacement(graph_, before), 0.1) << "a wrong loop under Cauchy must barely move the graph";
  const EdgeResidual r = graph_.Residual(wrong);
  EXPECT_GT(r.chi2, 1e4) << "the wrong loop should stand out by its residual";
  EXPECT_LT(r.robust_weight, 1e-3);
  EXPECT_LT(graph_.Residual(0).chi2, 50.0) << "odometry edges stay consistent";
  // Disabling the edge and re-optimizing restores the solution.
  graph_.SetEdgeEnabled(wrong, false);
  graph_.Optimize();
  EXPECT_LT(MaxDisplacement(graph_, before), 5e-3) << "within the solver tolerance";
  EXPECT_FALSE(graph_.Edges()[wrong].enabled);
}

TEST_F(SquareLoop, SameWrongLoopWithoutRobustLossDragsTheGraph) {
  // Control for the test above: the identical constraint with a quadratic cost does move nodes.
  AddTrueLoop(kLoopNode, 0);
  graph_.Optimize();
  const std::vector<Eigen::Isometry3d> before = Poses(graph_);
  graph_.AddEdge(kPerSide, 3 * kPerSide, EdgeKind::kOdometry, Eigen::Isometry3d::Identity(),
                 LoopCovariance());
  graph_.Optimize();
  EXPECT_GT(MaxDisplacement(graph_, before), 2.0);
}

TEST_F(SquareLoop, ChainCovarianceEqualsFirstOrderComposition) {
  graph_.Optimize();
  const RelativeCovariances rel = graph_.ComputeRelativeCovariances(5, {5, 20, 2});
  ASSERT_TRUE(rel.ok) << rel.reason;
  for (auto [from, to] : {std::pair{5, 20}, std::pair{5, 2}}) {
    UncertainPose expected;  // compose odometry edges from → to (inverted when going back)
    for (int i = std::min(from, to); i < std::max(from, to); ++i)
      expected = Compose(expected, UncertainPose{laps_.T_i_next[i], laps_.odom_cov});
    if (to < from) expected = Inverse(expected);
    const UncertainPose& got = rel.T_ref_node.at(to);
    EXPECT_LT(Ominus(got.T, expected.T).norm(), 1e-6) << from << "→" << to;
    EXPECT_LT((got.cov - expected.cov).norm(), 1e-6 * expected.cov.norm())
        << from << "→" << to << "\ngot\n" << got.cov << "\nexpected\n" << expected.cov;
  }
  EXPECT_LT(rel.T_ref_node.at(5).cov.norm(), 1e-15);
}

TEST_F(SquareLoop, LoopShrinksRelativeUncertainty) {
  graph_.Optimize();
  const RelativeCovariances open = graph_.ComputeRelativeCovariances(0, {kLoopNode - 1});
  AddTrueLoop(kLoopNode, 0);
  graph_.Optimize();
  const RelativeCovariances closed = graph_.ComputeRelativeCovariances(0, {kLoopNode - 1});
  ASSERT_TRUE(open.ok && closed.ok) << open.reason << closed.reason;
  const double tr_open = open.T_ref_node.at(kLoopNode - 1).cov.bottomRightCorner<3, 3>().trace();
  const double tr_closed = closed.T_ref_node.at(kLoopNode - 1).cov.bottomRightCorner<3, 3>().trace();
  EXPECT_LT(tr_closed, 0.1 * tr_open) << tr_open << " → " << tr_closed << " m²";
}

TEST(PoseGraph, RejectsBadInput) {
  PoseGraph g;
  g.AddNode(0, NodeKind::kSubmap, Eigen::Isometry3d::Identity());
  g.AddNode(1, NodeKind::kKeyframe, Eigen::Isometry3d::Identity());
  EXPECT_THROW(g.AddNode(1, NodeKind::kSubmap, Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(g.AddEdge(0, 7, EdgeKind::kOdometry, Eigen::Isometry3d::Identity(), Matrix6d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(g.AddEdge(0, 1, EdgeKind::kOdometry, Eigen::Isometry3d::Identity(), Matrix6d::Zero()),
               std::invalid_argument);
  EXPECT_EQ(g.Kind(1), NodeKind::kKeyframe);
  PoseGraphConfig bad;
  bad.cauchy_scale = 0.0;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("cauchy_scale"), std::string::npos) << why;
}

}  // namespace
}  // namespace regolith::slam
