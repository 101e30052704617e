// Relative covariances for the candidate queue at a cost independent of the graph size.
//
// The pipeline's graph is an odometry chain of submap origins plus a few loop edges. For ref r
// and a node n, both on the chain at positions p_r, p_n:
//  * No loop in between: when no enabled off-chain edge touches a chain position beyond
//    min(p_r, p_n), the stretch between them hangs off the rest of the graph by one node, so
//    the marginal of T_r_n is exactly the first-order composition of its odometry edges
//    (OdometryChain::Compose, O(log n)) — what ceres::Covariance returns, without the O(graph)
//    factorisation.
//  * Across loops: a local marginal on a small graph. Its nodes are r, the queried nodes and the
//    endpoints of the K = covariance_max_loops loop edges nearest (along the chain) to them;
//    consecutive nodes along the chain are joined by the composed chain stretch between them
//    (exact marginalisation of the nodes in between), and the K loop edges are kept as they
//    are. The information matrix H = Σ Jᵀ Σ_e⁻¹ J (right perturbations, J_a = −Ad(T̂_ab⁻¹),
//    J_b = I at the current estimates T̂, se3.h BetweenJacobians) is solved densely with r
//    held fixed, so the node blocks of H⁻¹ are the covariances of T_r_n. Approximations, both
//    measured in tests/slam/backend/test_pose_graph.cpp against ceres::Covariance:
//      - loop edges beyond the K nearest are dropped: dropping information can only enlarge
//        the marginal (conservative for the candidate inflation);
//      - each composed chain stretch is linearised at its measurements, not at the optimised
//        estimates: a difference of the order of the residuals the loops leave on the chain.
//    Cost: a dense (6·m)³ solve, m ≤ 1 + |ids| + 2K nodes, independent of the graph size.
#include "slam/backend/odometry_chain.h"
#include "slam/backend/pose_graph.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <map>
#include <set>

namespace regolith::slam {
namespace {

struct LoopRef {
  int edge_id;
  size_t pa, pb;  ///< chain positions of the endpoints
  size_t distance = 0;  ///< to the nearest queried position
};

size_t Gap(size_t a, size_t b) { return a > b ? a - b : b - a; }

}  // namespace

RelativeCovariances PoseGraph::ComputeRelativeCovariances(int64_t ref, const std::vector<int64_t>& ids) {
  const auto p_ref = chain_->Position(ref);
  bool on_chain = p_ref.has_value() && disabled_chain_edges_ == 0;
  for (int64_t id : ids) on_chain = on_chain && chain_->Position(id).has_value();
  std::vector<LoopRef> loops;
  for (int e : off_chain_edges_) {
    if (!on_chain) break;
    if (!edges_[e].enabled) continue;
    const auto pa = chain_->Position(edges_[e].from), pb = chain_->Position(edges_[e].to);
    if (!pa || !pb) on_chain = false;  // e.g. keyframe nodes: not handled here
    else loops.push_back({e, *pa, *pb});
  }
  if (!on_chain) return ComputeRelativeCovariancesCeres(ref, ids);
  size_t last_touched = 0;  // the highest chain position any loop touches
  bool any_loop = false;
  for (const LoopRef& l : loops) last_touched = std::max({last_touched, l.pa, l.pb}), any_loop = true;
  RelativeCovariances out;
  out.method = "chain";
  std::vector<int64_t> across;  // nodes with a loop between them and ref
  const Eigen::Isometry3d T_world_ref = Pose(ref);
  for (int64_t id : ids) {
    const size_t p = *chain_->Position(id);
    if (any_loop && std::min(p, *p_ref) < last_touched) {
      across.push_back(id);
      continue;
    }
    const UncertainPose c = p >= *p_ref ? chain_->Compose(*p_ref, p) : Inverse(chain_->Compose(p, *p_ref));
    out.T_ref_node[id] = {T_world_ref.inverse() * Pose(id), c.cov};
  }
  if (!across.empty()) {
    out.method = "local";
    if (!LocalMarginal(ref, across, &out)) return ComputeRelativeCovariancesCeres(ref, ids);
  }
  out.ok = true;
  return out;
}

bool PoseGraph::LocalMarginal(int64_t ref, const std::vector<int64_t>& ids, RelativeCovariances* out) const {
  std::set<size_t> queried{*chain_->Position(ref)};
  for (int64_t id : ids) queried.insert(*chain_->Position(id));
  std::vector<LoopRef> loops;
  for (int e : off_chain_edges_) {
    if (!edges_[e].enabled) continue;
    LoopRef l{e, *chain_->Position(edges_[e].from), *chain_->Position(edges_[e].to)};
    l.distance = SIZE_MAX;
    for (size_t q : queried) l.distance = std::min({l.distance, Gap(l.pa, q), Gap(l.pb, q)});
    loops.push_back(l);
  }
  std::sort(loops.begin(), loops.end(), [](const LoopRef& a, const LoopRef& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.edge_id > b.edge_id;  // nearest, newest
  });
  loops.resize(std::min(loops.size(), static_cast<size_t>(config_.covariance_max_loops)));
  std::set<size_t> nodes = queried;
  for (const LoopRef& l : loops) nodes.insert({l.pa, l.pb});
  const size_t p_ref = *chain_->Position(ref);
  std::map<size_t, int> index;  // chain position → block in H (ref has none: held fixed)
  for (size_t p : nodes)
    if (p != p_ref) index.emplace(p, static_cast<int>(index.size()));
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(6 * index.size(), 6 * index.size());
  auto add_edge = [&](size_t pa, size_t pb, const Matrix6d& cov) {
    const Eigen::Isometry3d T_ab = Pose(chain_->NodeAt(pa)).inverse() * Pose(chain_->NodeAt(pb));
    const Matrix6d Ja = -Adjoint(T_ab.inverse());
    const Matrix6d info = cov.inverse();
    const auto ia = index.find(pa), ib = index.find(pb);
    if (ia != index.end()) H.block<6, 6>(6 * ia->second, 6 * ia->second) += Ja.transpose() * info * Ja;
    if (ib != index.end()) H.block<6, 6>(6 * ib->second, 6 * ib->second) += info;
    if (ia != index.end() && ib != index.end()) {
      const Matrix6d cross = Ja.transpose() * info;
      H.block<6, 6>(6 * ia->second, 6 * ib->second) += cross;
      H.block<6, 6>(6 * ib->second, 6 * ia->second) += cross.transpose();
    }
  };
  for (auto it = nodes.begin(); std::next(it) != nodes.end(); ++it)
    add_edge(*it, *std::next(it), chain_->Compose(*it, *std::next(it)).cov);
  for (const LoopRef& l : loops) {
    const EdgeInfo& e = edges_[l.edge_id];
    add_edge(*chain_->Position(e.from), *chain_->Position(e.to), e.cov);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::MatrixXd cov = llt.solve(Eigen::MatrixXd::Identity(H.rows(), H.cols()));
  const Eigen::Isometry3d T_world_ref = Pose(ref);
  for (int64_t id : ids) {
    const size_t p = *chain_->Position(id);
    if (p == p_ref) {
      out->T_ref_node[id] = UncertainPose{};
      continue;
    }
    const int i = index.at(p);
    Matrix6d c = cov.block<6, 6>(6 * i, 6 * i);
    out->T_ref_node[id] = {T_world_ref.inverse() * Pose(id), 0.5 * (c + c.transpose())};
  }
  return true;
}

}  // namespace regolith::slam
