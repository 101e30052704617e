#include "slam/backend/pose_graph.h"

#include "slam/backend/odometry_chain.h"
#include "slam/backend/relative_pose_error.h"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/product_manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith::slam {
namespace {

[[noreturn]] void Fail(const std::string& what) { throw std::invalid_argument("PoseGraph: " + what); }

bool IsUsableCovariance(const Matrix6d& cov) {
  if (!IsCovariance(cov)) return false;
  return cov.llt().info() == Eigen::Success;  // strictly positive definite
}

}  // namespace

const char* ToString(NodeKind kind) { return kind == NodeKind::kSubmap ? "submap" : "keyframe"; }

const char* ToString(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::kOdometry: return "odometry";
    case EdgeKind::kKeyframeInSubmap: return "keyframe_in_submap";
    case EdgeKind::kLoopKeyframe: return "loop_keyframe";
    case EdgeKind::kLoopSubmap: return "loop_submap";
  }
  return "unknown";
}

bool IsLoop(EdgeKind kind) { return kind == EdgeKind::kLoopKeyframe || kind == EdgeKind::kLoopSubmap; }

PoseGraph::PoseGraph(const PoseGraphConfig& config)
    : config_(config),
      pose_manifold_(std::make_unique<
                     ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>>()) {
  std::string why;
  if (!config_.IsValid(&why)) Fail(why);
  ceres::Problem::Options options;
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.enable_fast_removal = true;  // SetEdgeEnabled(false) removes residual blocks
  problem_ = std::make_unique<ceres::Problem>(options);
  chain_ = std::make_unique<OdometryChain>();
}

PoseGraph::~PoseGraph() = default;

void PoseGraph::AddNode(int64_t id, NodeKind kind, const Eigen::Isometry3d& T_world_node) {
  if (nodes_.count(id)) Fail("node " + std::to_string(id) + " already exists");
  if (!T_world_node.matrix().allFinite()) Fail("node " + std::to_string(id) + " has a non-finite pose");
  Node& node = nodes_[id];
  node.kind = kind;
  Eigen::Map<Eigen::Quaterniond>(node.x) = Eigen::Quaterniond(T_world_node.linear()).normalized();
  Eigen::Map<Eigen::Vector3d>(node.x + 4) = T_world_node.translation();
  problem_->AddParameterBlock(node.x, 7, pose_manifold_.get());
  if (!has_fixed_node_) {
    // Gauge: a pose graph of relative constraints is invariant to a global SE(3) transform;
    // holding the first node constant removes those 6 degrees of freedom.
    problem_->SetParameterBlockConstant(node.x);
    fixed_node_ = id;
    has_fixed_node_ = true;
  }
}

int PoseGraph::AddEdge(int64_t from, int64_t to, EdgeKind kind, const Eigen::Isometry3d& T_from_to,
                       const Matrix6d& cov) {
  const std::string name = std::string(ToString(kind)) + " edge " + std::to_string(from) + "→" +
                           std::to_string(to);
  if (!nodes_.count(from) || !nodes_.count(to)) Fail(name + " references a missing node");
  if (from == to) Fail(name + " connects a node to itself");
  if (!T_from_to.matrix().allFinite()) Fail(name + " has a non-finite measurement");
  if (!IsUsableCovariance(cov)) Fail(name + " has a covariance that is not positive definite");
  EdgeInfo edge;
  edge.id = static_cast<int>(edges_.size());
  edge.from = from;
  edge.to = to;
  edge.kind = kind;
  edge.T_from_to = T_from_to;
  edge.cov = 0.5 * (cov + cov.transpose());
  edges_.push_back(edge);
  blocks_.push_back(nullptr);
  if (kind == EdgeKind::kOdometry && chain_->Extends(from, to)) {
    chain_->Append(from, to, edge.id, {edge.T_from_to, edge.cov});
  } else {
    off_chain_edges_.push_back(edge.id);
  }
  AddResidualBlock(edge.id);
  return edge.id;
}

void PoseGraph::AddResidualBlock(int edge_id) {
  const EdgeInfo& edge = edges_[edge_id];
  Node& a = GetNode(edge.from);
  Node& b = GetNode(edge.to);
  ceres::CostFunction* cost =
      RelativePoseError::Create(edge.T_from_to, RelativePoseError::SqrtInformation(edge.cov));
  // Odometry and keyframe-in-submap edges come from the (trusted) odometry: quadratic cost.
  ceres::LossFunction* loss = IsLoop(edge.kind) ? new ceres::CauchyLoss(config_.cauchy_scale) : nullptr;
  blocks_[edge_id] = problem_->AddResidualBlock(cost, loss, a.x, b.x);
}

void PoseGraph::SetEdgeEnabled(int edge_id, bool enabled) {
  if (edge_id < 0 || edge_id >= static_cast<int>(edges_.size())) Fail("no edge " + std::to_string(edge_id));
  EdgeInfo& edge = edges_[edge_id];
  if (edge.enabled == enabled) return;
  edge.enabled = enabled;
  const auto p = chain_->Position(edge.to);
  if (p && *p > 0 && chain_->EdgeAt(*p - 1) == edge_id) disabled_chain_edges_ += enabled ? -1 : 1;
  if (enabled) {
    AddResidualBlock(edge_id);
  } else {
    problem_->RemoveResidualBlock(blocks_[edge_id]);
    blocks_[edge_id] = nullptr;
  }
}

OptimizeSummary PoseGraph::Optimize() {
  OptimizeSummary out;
  if (problem_->NumResidualBlocks() == 0) {
    out.converged = true;
    out.reason = "no enabled edges";
    return out;
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = config_.max_iterations;
  options.function_tolerance = config_.function_tolerance;
  options.initial_trust_region_radius = config_.initial_trust_region_radius;
  options.num_threads = config_.num_threads;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem_.get(), &summary);
  out.converged = summary.IsSolutionUsable();
  out.reason = summary.message;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  return out;
}

bool PoseGraph::HasNode(int64_t id) const { return nodes_.count(id) > 0; }

PoseGraph::Node& PoseGraph::GetNode(int64_t id) {
  auto it = nodes_.find(id);
  if (it == nodes_.end()) Fail("no node " + std::to_string(id));
  return it->second;
}

const PoseGraph::Node& PoseGraph::GetNode(int64_t id) const {
  auto it = nodes_.find(id);
  if (it == nodes_.end()) Fail("no node " + std::to_string(id));
  return it->second;
}

Eigen::Isometry3d PoseGraph::Pose(int64_t id) const {
  const Node& node = GetNode(id);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Map<const Eigen::Quaterniond>(node.x).normalized().toRotationMatrix();
  T.translation() = Eigen::Map<const Eigen::Vector3d>(node.x + 4);
  return T;
}

NodeKind PoseGraph::Kind(int64_t id) const { return GetNode(id).kind; }

std::vector<int64_t> PoseGraph::NodeIds() const {
  std::vector<int64_t> ids;
  ids.reserve(nodes_.size());
  for (const auto& [id, node] : nodes_) ids.push_back(id);
  return ids;
}

int64_t PoseGraph::FixedNode() const {
  if (!has_fixed_node_) Fail("the graph has no nodes");
  return fixed_node_;
}

EdgeResidual PoseGraph::Residual(int edge_id) const {
  if (edge_id < 0 || edge_id >= static_cast<int>(edges_.size())) Fail("no edge " + std::to_string(edge_id));
  const EdgeInfo& edge = edges_[edge_id];
  const Node& a = GetNode(edge.from);
  const Node& b = GetNode(edge.to);
  // The unwhitened error: evaluate the functor with S = I, then whiten with Σ⁻¹.
  const RelativePoseError error(edge.T_from_to, Matrix6d::Identity());
  EdgeResidual out;
  out.edge_id = edge_id;
  error(a.x, b.x, out.error.data());
  out.chi2 = out.error.dot(edge.cov.ldlt().solve(out.error));
  if (IsLoop(edge.kind)) {
    const double c2 = config_.cauchy_scale * config_.cauchy_scale;
    out.robust_weight = 1.0 / (1.0 + out.chi2 / c2);  // ρ'(s) of ρ(s) = c²·log(1 + s/c²)
  }
  return out;
}

}  // namespace regolith::slam
