// The relative-pose residual where node quaternions lie in opposite hemispheres: Eigen's
// matrix-to-quaternion conversion switches branch where tr R = 0 (|yaw| = 120°), so headings of
// −118° and −122° get quaternions q and −q' of nearby rotations. The rotation error must keep its
// sign, else the cross terms of a correlated covariance act the wrong way round.
#include <gtest/gtest.h>

#include <cmath>

#include "slam/backend/pose_graph.h"
#include "slam/common/se3.h"

namespace regolith::slam {
namespace {

Eigen::Isometry3d Yaw(double deg, const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = t;
  return T;
}

TEST(RelativePoseResidual, KeepsTheSignOfTheRotationErrorAcrossAQuaternionHemisphereSwitch) {
  const Eigen::Isometry3d T_w_a = Yaw(-118.0);
  const Eigen::Isometry3d T_a_b_meas = Yaw(-4.0, Eigen::Vector3d(1.0, 0.0, 0.0));
  Vector6d xi;
  xi << 0.0, 0.0, 0.01, 0.02, -0.01, 0.0;  // [φ; ρ] right perturbation of b
  const Eigen::Isometry3d T_w_b = T_w_a * T_a_b_meas * ExpSE3(xi);  // heading −121.4°
  ASSERT_LT(Eigen::Quaterniond(T_w_a.rotation()).dot(Eigen::Quaterniond(T_w_b.rotation())), 0.0)
      << "the fixture must put the two node quaternions in opposite hemispheres";
  PoseGraph graph;
  graph.AddNode(0, NodeKind::kSubmap, T_w_a);
  graph.AddNode(1, NodeKind::kSubmap, T_w_b);
  Matrix6d cov = Matrix6d::Identity() * 1e-4;
  cov(2, 3) = cov(3, 2) = 0.8e-4;  // yaw strongly correlated with x, as odometry edges are
  const int edge = graph.AddEdge(0, 1, EdgeKind::kOdometry, T_a_b_meas, cov);
  const EdgeResidual r = graph.Residual(edge);
  // e = [2·vec(δq); δp] equals ξ to first order (second-order terms ~ |φ|·|ρ| = 2e-4).
  EXPECT_LT((r.error - xi).cwiseAbs().maxCoeff(), 5e-4) << "error " << r.error.transpose() << " vs ξ " << xi.transpose();
  EXPECT_NEAR(r.chi2, xi.dot(cov.ldlt().solve(xi)), 0.05 * r.chi2);
}

TEST(RelativePoseResidual, OptimizingAConsistentChainAcrossTheSwitchMovesNothing) {
  PoseGraph graph;
  Eigen::Isometry3d T = Yaw(-105.0, Eigen::Vector3d(2, 1, 0));
  graph.AddNode(0, NodeKind::kSubmap, T);
  Matrix6d cov = Matrix6d::Identity() * 1e-4;
  cov(2, 4) = cov(4, 2) = 0.5e-4;
  const Eigen::Isometry3d step = Yaw(-5.0, Eigen::Vector3d(1.0, 0.0, 0.0));
  for (int i = 1; i < 6; ++i) {  // headings −110° ... −130°
    T = T * step;
    graph.AddNode(i, NodeKind::kSubmap, T);
    graph.AddEdge(i - 1, i, EdgeKind::kOdometry, step, cov);
  }
  std::vector<Eigen::Isometry3d> before;
  for (int i = 0; i < 6; ++i) before.push_back(graph.Pose(i));
  graph.Optimize();
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT((graph.Pose(i).translation() - before[i].translation()).norm(), 1e-9) << "node " << i;
  }
}

}  // namespace
}  // namespace regolith::slam
