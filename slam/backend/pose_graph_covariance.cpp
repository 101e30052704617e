// Marginal covariances of relative node poses from the pose graph (ceres::Covariance).
//
// A node is one block [q_world; p_world] on ProductManifold<EigenQuaternionManifold,
// EuclideanManifold<3>>, tangent [δ_q; δ_p]. EigenQuaternionManifold's Plus is a LEFT
// perturbation with half-angle tangent: q ⊕ δ = [sin|δ|·δ/|δ|, cos|δ|] ⊗ q, i.e. R' = Exp(2δ)·R,
// and p is additive in the world frame. Our convention is the right perturbation
// T' = T·Exp([φ; ρ]) ≈ (R·Exp(φ), p + R·ρ) (slam/common/se3.h). Matching first orders:
// Exp(2δ_q)·R = R·Exp(2Rᵀδ_q) ⇒ φ = 2Rᵀδ_q, and p + δ_p = p + R·ρ ⇒ ρ = Rᵀδ_p. So covariances
// convert as J_a·C_ab·J_bᵀ with J = blockdiag(2Rᵀ, Rᵀ).
#include "slam/backend/pose_graph.h"

#include <ceres/covariance.h>
#include <ceres/problem.h>

#include <set>
#include <utility>

namespace regolith::slam {
namespace {

using BlockPair = std::pair<const double*, const double*>;
using RowMajor6d = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;

struct NodeBlock {
  const double* x;
  Matrix6d J;  // Ceres tangent → ours
  Eigen::Isometry3d T;
};

void AddPair(const double* a, const double* b, std::set<BlockPair>* pairs) {
  if (!pairs->count({b, a})) pairs->insert({a, b});  // Ceres wants each unordered pair once
}

// Cross-covariance of the right perturbations of nodes a and b, in our tangent.
Matrix6d Cross(const ceres::Covariance& covariance, const NodeBlock& a, const NodeBlock& b) {
  RowMajor6d C;
  covariance.GetCovarianceBlockInTangentSpace(a.x, b.x, C.data());
  return a.J * Matrix6d(C) * b.J.transpose();
}

}  // namespace

RelativeCovariances PoseGraph::ComputeRelativeCovariancesCeres(int64_t ref, const std::vector<int64_t>& ids) {
  RelativeCovariances out;
  out.method = "ceres";
  auto block_of = [this](int64_t id) {
    NodeBlock b{GetNode(id).x, Matrix6d::Zero(), Pose(id)};
    b.J.topLeftCorner<3, 3>() = 2.0 * b.T.linear().transpose();
    b.J.bottomRightCorner<3, 3>() = b.T.linear().transpose();
    return b;
  };
  const NodeBlock r = block_of(ref);
  std::set<BlockPair> pairs;
  AddPair(r.x, r.x, &pairs);
  for (int64_t id : ids) {
    const double* x = GetNode(id).x;
    AddPair(x, x, &pairs);
    AddPair(r.x, x, &pairs);
  }
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;
  options.num_threads = config_.num_threads;
  ceres::Covariance covariance(options);
  if (!covariance.Compute(std::vector<BlockPair>(pairs.begin(), pairs.end()), problem_.get())) {
    out.reason = "ceres::Covariance failed (rank-deficient graph: a node without constraints?)";
    return out;
  }
  const UncertainPose w_r{r.T, Cross(covariance, r, r)};
  for (int64_t id : ids) {
    if (id == ref) {
      out.T_ref_node[id] = UncertainPose{};
      continue;
    }
    const NodeBlock n = block_of(id);
    out.T_ref_node[id] = Between(w_r, UncertainPose{n.T, Cross(covariance, n, n)}, Cross(covariance, r, n));
  }
  out.ok = true;
  return out;
}

}  // namespace regolith::slam
