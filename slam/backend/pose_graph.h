#pragma once
// Pose graph of submap origins and matched keyframes (DESIGN.md §4 backend/posegraph).
//
// Nodes are T_world_node; edges are relative-pose constraints T_from_to with a covariance of a
// right perturbation in tangent order [rotation, translation] (slam/common/se3.h, residual in
// relative_pose_error.h). Odometry and keyframe-in-submap edges use a plain quadratic cost;
// loop edges (inter-keyframe, inter-submap) use a Cauchy loss so that a wrong loop cannot drag
// the graph far. Gauge: the first node added is held constant. Optimize() warm-starts from the
// current estimates, so calling it after each new constraint is cheap.
#include "slam/common/se3.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ceres {
class Problem;
class Manifold;
namespace internal {
class ResidualBlock;
}  // namespace internal
}  // namespace ceres

namespace regolith::slam {

enum class NodeKind { kSubmap, kKeyframe };
enum class EdgeKind { kOdometry, kKeyframeInSubmap, kLoopKeyframe, kLoopSubmap };
const char* ToString(NodeKind kind);
const char* ToString(EdgeKind kind);
bool IsLoop(EdgeKind kind);

struct PoseGraphConfig {
  /// Cauchy scale c on the whitened loop residual [σ]: ρ(s) = c²·log(1 + s/c²), s = ‖r‖².
  /// Trade-off (IRLS on one loop against a chain): a correct loop with innovation d σ closes
  /// from the odometry warm start without a local-minimum barrier while c² ≳ 0.2·d², and a wrong
  /// loop at D σ drags the graph by ≈ c²/D² of its claimed offset. c = 1 left correct loops
  /// with 3–5σ innovation half-closed on the synthetic square; c = 2 closed all 30 seeds.
  double cauchy_scale = 2.0;
  int max_iterations = 50;           ///< Levenberg–Marquardt iterations per Optimize() [-]
  double function_tolerance = 1e-6;  ///< stop when the relative cost change is below this [-]
  /// Levenberg–Marquardt initial trust-region radius [-]. Large: near Gauss–Newton steps from
  /// the warm start (the first loop closure at 1000 submaps took 11 instead of 18 iterations
  /// than with Ceres' default 1e4); LM still rejects steps that raise the cost.
  double initial_trust_region_radius = 1e8;
  int num_threads = 1;               ///< Ceres threads [-]
  bool IsValid(std::string* why) const;
};

struct OptimizeSummary {
  bool converged = false;   ///< Ceres reported a usable solution
  std::string reason;       ///< Ceres' termination message
  int iterations = 0;       ///< LM iterations [-]
  double initial_cost = 0;  ///< ½Σρ(‖r‖²) before [-]
  double final_cost = 0;    ///< ½Σρ(‖r‖²) after [-]
};

struct EdgeInfo {
  int id = -1;
  int64_t from = 0, to = 0;
  EdgeKind kind = EdgeKind::kOdometry;
  Eigen::Isometry3d T_from_to = Eigen::Isometry3d::Identity();  ///< the measurement
  Matrix6d cov = Matrix6d::Identity();                          ///< [rad², rad·m, m²]
  bool enabled = true;
};

struct EdgeResidual {
  int edge_id = -1;
  Vector6d error = Vector6d::Zero();  ///< [2·vec(δq); δp] of T_meas⁻¹·T_est [rad, m]
  double chi2 = 0.0;                  ///< squared Mahalanobis distance eᵀΣ⁻¹e [-]
  double robust_weight = 1.0;         ///< ρ'(chi2): 1 for quadratic edges, < 1 when down-weighted [-]
};

/// Covariance of T_ref_node for each requested node (marginals of the graph, first order).
struct RelativeCovariances {
  bool ok = false;
  std::string reason;                              ///< why Ceres could not compute them
  std::map<int64_t, UncertainPose> T_ref_node;     ///< node id → T_ref_node with its covariance
};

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
  /// Marginal covariances of T_ref_node for each id (ceres::Covariance, sparse QR).
  RelativeCovariances ComputeRelativeCovariances(int64_t ref, const std::vector<int64_t>& ids);

 private:
  struct Node {
    NodeKind kind = NodeKind::kSubmap;
    double x[7] = {0, 0, 0, 1, 0, 0, 0};  ///< [q_world_node (x, y, z, w); p_world_node [m]]
  };
  Node& GetNode(int64_t id);
  const Node& GetNode(int64_t id) const;
  void AddResidualBlock(int edge_id);

  PoseGraphConfig config_;
  std::unique_ptr<ceres::Manifold> pose_manifold_;
  std::unique_ptr<ceres::Problem> problem_;
  std::map<int64_t, Node> nodes_;  // std::map: stable addresses for Ceres parameter blocks
  int64_t fixed_node_ = -1;
  bool has_fixed_node_ = false;
  std::vector<EdgeInfo> edges_;
  std::vector<ceres::internal::ResidualBlock*> blocks_;  // per edge; nullptr while disabled
};

}  // namespace regolith::slam
