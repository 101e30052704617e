#pragma once
// Pose graph of submap origins and matched keyframes (DESIGN.md §4 backend/posegraph).
//
// Nodes are T_world_node; edges are relative-pose constraints T_from_to with a covariance of a
// right perturbation in tangent order [rotation, translation] (slam/common/se3.h, residual in
// relative_pose_error.h). Odometry and keyframe-in-submap edges use a plain quadratic cost;
// loop edges (inter-keyframe, inter-submap) use a Cauchy loss so that a wrong loop cannot drag
// the graph far. Gauge: the first node added is held constant. Optimize() warm-starts from the
// current estimates, so calling it after each new constraint is cheap.
#include "slam/backend/pose_graph_types.h"

#include <ceres/problem.h>  // ceres::Problem, ceres::ResidualBlockId

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ceres {
class Manifold;
}  // namespace ceres

namespace regolith::slam {

class OdometryChain;

class PoseGraph {
 public:
  explicit PoseGraph(const PoseGraphConfig& config = {});
  ~PoseGraph();
  PoseGraph(const PoseGraph&) = delete;
  PoseGraph& operator=(const PoseGraph&) = delete;

  /// Ids are unique across kinds. The first node added is fixed (the gauge).
  void AddNode(int64_t id, NodeKind kind, const Eigen::Isometry3d& T_world_node);
  /// Adds a constraint on T_from_to; returns its edge id. Both nodes must exist.
  int AddEdge(int64_t from, int64_t to, EdgeKind kind, const Eigen::Isometry3d& T_from_to,
              const Matrix6d& cov);
  /// A disabled edge is removed from the problem but kept (and still exported as disabled).
  void SetEdgeEnabled(int edge_id, bool enabled);
  /// Re-optimizes from the current estimates (warm start).
  OptimizeSummary Optimize();

  bool HasNode(int64_t id) const;
  Eigen::Isometry3d Pose(int64_t id) const;
  NodeKind Kind(int64_t id) const;
  std::vector<int64_t> NodeIds() const;  ///< ascending
  int64_t FixedNode() const;
  const std::vector<EdgeInfo>& Edges() const { return edges_; }
  const PoseGraphConfig& config() const { return config_; }

  /// Error of one edge at the current estimates (also for disabled edges).
  EdgeResidual Residual(int edge_id) const;
  /// Covariances of T_ref_node for each id, at a cost independent of the graph size when ref
  /// and ids are on the odometry chain: exact chain composition where no loop lies between
  /// ref and the node, a bounded local marginal otherwise (pose_graph_local_covariance.cpp);
  /// falls back to ComputeRelativeCovariancesCeres for nodes off the chain.
  RelativeCovariances ComputeRelativeCovariances(int64_t ref, const std::vector<int64_t>& ids);
  /// The full marginals (ceres::Covariance, sparse QR over the whole Jacobian): O(graph).
  RelativeCovariances ComputeRelativeCovariancesCeres(int64_t ref, const std::vector<int64_t>& ids);

 private:
  struct Node {
    NodeKind kind = NodeKind::kSubmap;
    double x[7] = {0, 0, 0, 1, 0, 0, 0};  ///< [q_world_node (x, y, z, w); p_world_node [m]]
  };
  Node& GetNode(int64_t id);
  const Node& GetNode(int64_t id) const;
  void AddResidualBlock(int edge_id);
  bool LocalMarginal(int64_t ref, const std::vector<int64_t>& ids, RelativeCovariances* out) const;

  PoseGraphConfig config_;
  std::unique_ptr<ceres::Manifold> pose_manifold_;
  std::unique_ptr<ceres::Problem> problem_;
  std::map<int64_t, Node> nodes_;  // std::map: stable addresses for Ceres parameter blocks
  int64_t fixed_node_ = -1;
  bool has_fixed_node_ = false;
  std::vector<EdgeInfo> edges_;
  std::vector<ceres::ResidualBlockId> blocks_;  // per edge; nullptr while disabled
  std::unique_ptr<OdometryChain> chain_;        // the odometry chain, for relative covariances
  std::vector<int> off_chain_edges_;            // every edge that is not a chain edge
  int disabled_chain_edges_ = 0;
};

}  // namespace regolith::slam
