// g2o export: the file parses back to the same nodes, measurements and covariances, and the
// converted information gives g2o's own EdgeSE3 error the same Mahalanobis distance as ours.
#include "slam/backend/g2o_export.h"

#include "tests/slam/backend/synthetic_graph.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>

namespace regolith::slam {
namespace {

Eigen::Isometry3d ReadPose(std::istream& is) {
  double x, y, z, qx, qy, qz, qw;
  is >> x >> y >> z >> qx >> qy >> qz >> qw;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

struct ParsedEdge {
  int64_t from, to;
  Eigen::Isometry3d T;
  Matrix6d info;
};

TEST(G2oExport, ParsesBackToTheGraph) {
  const auto laps = testing::MakeSquareLaps(12, 5, 5.0, 0.02, /*seed=*/5);
  PoseGraph graph;
  testing::FillGraph(laps, &graph);
  Matrix6d loop_cov = testing::LoopCovariance();
  loop_cov(0, 4) = loop_cov(4, 0) = 1e-5;  // a rotation–translation cross term must survive
  graph.AddEdge(11, 1, EdgeKind::kLoopSubmap, laps.T_world_gt[11].inverse() * laps.T_world_gt[1], loop_cov);
  const int disabled = graph.AddEdge(3, 9, EdgeKind::kLoopKeyframe, Eigen::Isometry3d::Identity(), loop_cov);
  graph.SetEdgeEnabled(disabled, false);
  graph.Optimize();

  std::stringstream ss;
  WriteG2o(graph, ss);
  std::map<int64_t, Eigen::Isometry3d> vertices;
  std::vector<ParsedEdge> edges;
  int fixed = -1, comments = 0;
  for (std::string line; std::getline(ss, line);) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "VERTEX_SE3:QUAT") {
      int64_t id;
      ls >> id;
      vertices[id] = ReadPose(ls);
    } else if (tag == "EDGE_SE3:QUAT") {
      ParsedEdge e;
      ls >> e.from >> e.to;
      e.T = ReadPose(ls);
      for (int r = 0; r < 6; ++r)
        for (int c = r; c < 6; ++c) {
          ls >> e.info(r, c);
          e.info(c, r) = e.info(r, c);
        }
      ASSERT_FALSE(ls.fail()) << "short EDGE line: " << line;
      std::string extra;
      EXPECT_FALSE(ls >> extra) << "trailing tokens: " << line;
      edges.push_back(e);
    } else if (tag == "FIX") {
      ls >> fixed;
    } else if (tag == "#") {
      ++comments;
    } else {
      ADD_FAILURE() << "unexpected line: " << line;
    }
  }
  EXPECT_EQ(vertices.size(), 12u);
  ASSERT_EQ(edges.size(), 12u) << "11 odometry + 1 enabled loop";
  EXPECT_EQ(comments, 1) << "the disabled edge is a comment";
  EXPECT_EQ(fixed, 0);
  for (const auto& [id, T] : vertices)
    EXPECT_LT(Ominus(T, graph.Pose(id)).norm(), 1e-9) << "vertex " << id;
  for (size_t i = 0; i < edges.size(); ++i) {
    const EdgeInfo& ref = graph.Edges()[i];
    EXPECT_EQ(edges[i].from, ref.from);
    EXPECT_EQ(edges[i].to, ref.to);
    EXPECT_LT(Ominus(edges[i].T, ref.T_from_to).norm(), 1e-9) << "edge " << i;
    const Matrix6d cov = CovarianceFromG2oInformation(edges[i].info);
    EXPECT_LT((cov - ref.cov).norm(), 1e-9 * ref.cov.norm()) << "edge " << i << "\n" << cov;
  }
}

TEST(G2oExport, InformationMatchesG2oErrorDefinition) {
  // g2o EdgeSE3: Δ = T_meas⁻¹·T_from⁻¹·T_to, e = [Δ.t; Δ.q.vec]. For a small Δ the g2o
  // Mahalanobis distance must equal ours, eᵀΣ⁻¹e with e = Log(Δ) in [φ; ρ].
  std::mt19937_64 rng(9);
  const Matrix6d cov = testing::LoopCovariance() + 1e-5 * Matrix6d::Ones();
  const Matrix6d info_g2o = G2oInformation(cov);
  std::normal_distribution<double> n(0.0, 1e-3);
  for (int k = 0; k < 20; ++k) {
    Vector6d xi;
    for (int i = 0; i < 6; ++i) xi(i) = n(rng);
    const Eigen::Isometry3d delta = ExpSE3(xi);
    Eigen::Quaterniond q(delta.linear());
    if (q.w() < 0) q.coeffs() *= -1.0;
    Vector6d e_g2o;
    e_g2o << delta.translation(), q.vec();
    const double ours = xi.dot(cov.inverse() * xi);
    const double theirs = e_g2o.dot(info_g2o * e_g2o);
    EXPECT_NEAR(theirs, ours, 1e-3 * ours) << "sample " << k;
  }
}

TEST(G2oExport, UnwritablePathNamesIt) {
  PoseGraph graph;
  graph.AddNode(0, NodeKind::kSubmap, Eigen::Isometry3d::Identity());
  try {
    WriteG2oFile(graph, "/nonexistent-dir/graph.g2o");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/graph.g2o"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace regolith::slam
