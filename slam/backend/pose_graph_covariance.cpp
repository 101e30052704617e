// Marginal covariances of relative node poses from the pose graph (ceres::Covariance).
//
// Ceres parameterizes a node by p_world (additive, world frame) and q_world on the
// EigenQuaternionManifold, whose Plus is a LEFT perturbation with half-angle tangent:
// q ⊕ δ = [sin|δ|·δ/|δ|, cos|δ|] ⊗ q, i.e. R' = Exp(2δ)·R. Our convention is the right
// perturbation T' = T·Exp([φ; ρ]) ≈ (R·Exp(φ), p + R·ρ) (slam/common/se3.h). Matching first
// orders: Exp(2δ_q)·R = R·Exp(2Rᵀδ_q) ⇒ φ = 2Rᵀδ_q, and p + δ_p = p + R·ρ ⇒ ρ = Rᵀδ_p. So a node's
// covariance in our tangent is J·C·Jᵀ with J = blockdiag(2Rᵀ, Rᵀ) over Ceres' [δ_q; δ_p].
#include "slam/backend/pose_graph.h"

#include <ceres/covariance.h>
#include <ceres/problem.h>

#include <set>
#include <utility>

namespace regolith::slam {
namespace {

using BlockPair = std::pair<const double*, const double*>;
using RowMajor3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

struct NodeBlocks {
  const double* q;
  const double* p;
  Eigen::Isometry3d T;
};

void AddPair(const double* a, const double* b, std::set<BlockPair>* pairs) {
  // Ceres wants each unordered pair once.
  if (pairs->count({b, a})) return;
  pairs->insert({a, b});
}

Matrix3d GetBlock(const ceres::Covariance& covariance, const double* a, const double* b) {
  RowMajor3d block;
  covariance.GetCovarianceBlockInTangentSpace(a, b, block.data());
  return block;
}

// Ceres tangent covariance between nodes x and y, ordered [δ_q; δ_p] for each.
Matrix6d CeresCross(const ceres::Covariance& covariance, const NodeBlocks& x, const NodeBlocks& y) {
  Matrix6d C;
  C.block<3, 3>(0, 0) = GetBlock(covariance, x.q, y.q);
  C.block<3, 3>(0, 3) = GetBlock(covariance, x.q, y.p);
  C.block<3, 3>(3, 0) = GetBlock(covariance, x.p, y.q);
  C.block<3, 3>(3, 3) = GetBlock(covariance, x.p, y.p);
  return C;
}

Matrix6d CeresToRightTangent(const Eigen::Isometry3d& T) {
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>() = 2.0 * T.linear().transpose();
  J.bottomRightCorner<3, 3>() = T.linear().transpose();
  return J;
}

}  // namespace

RelativeCovariances PoseGraph::ComputeRelativeCovariances(int64_t ref, const std::vector<int64_t>& ids) {
  RelativeCovariances out;
  auto blocks_of = [this](int64_t id) {
    const Node& node = GetNode(id);
    return NodeBlocks{node.q, node.p, Pose(id)};
  };
  const NodeBlocks r = blocks_of(ref);
  std::set<BlockPair> pairs;
  for (const double* a : {r.q, r.p})
    for (const double* b : {r.q, r.p}) AddPair(a, b, &pairs);
  for (int64_t id : ids) {
    if (id == ref) continue;
    const NodeBlocks n = blocks_of(id);
    for (const double* a : {n.q, n.p}) {
      for (const double* b : {n.q, n.p}) AddPair(a, b, &pairs);
      for (const double* b : {r.q, r.p}) AddPair(a, b, &pairs);
    }
  }
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;
  options.num_threads = config_.num_threads;
  ceres::Covariance covariance(options);
  const std::vector<BlockPair> pair_list(pairs.begin(), pairs.end());
  if (!covariance.Compute(pair_list, problem_.get())) {
    out.reason = "ceres::Covariance failed (rank-deficient graph: a node without constraints?)";
    return out;
  }
  const Matrix6d J_r = CeresToRightTangent(r.T);
  const UncertainPose w_r{r.T, J_r * CeresCross(covariance, r, r) * J_r.transpose()};
  for (int64_t id : ids) {
    if (id == ref) {
      out.T_ref_node[id] = UncertainPose{};
      continue;
    }
    const NodeBlocks n = blocks_of(id);
    const Matrix6d J_n = CeresToRightTangent(n.T);
    const UncertainPose w_n{n.T, J_n * CeresCross(covariance, n, n) * J_n.transpose()};
    const Matrix6d cross = J_r * CeresCross(covariance, r, n) * J_n.transpose();
    out.T_ref_node[id] = Between(w_r, w_n, cross);
  }
  out.ok = true;
  return out;
}

}  // namespace regolith::slam
