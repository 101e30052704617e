#pragma once
// The odometry chain of a pose graph: submap origins joined by consecutive odometry edges, in
// the order they were added, with the composition of any stretch of it in O(log n).
//
// Composition of uncertain transforms (se3.h Compose) is associative, (ab)c = a(bc), because
// the adjoint is a homomorphism, Ad(T_bc⁻¹)·Ad(T_ab⁻¹) = Ad((T_ab·T_bc)⁻¹). So the chain keeps a
// binary tree of compositions, level l holding the stretches [m·2^l, (m+1)·2^l), filled as
// edges are appended; any stretch [a, b) is the left-to-right composition of O(log n) blocks.
// Between submaps joined only by this chain (no loop in between), that composition is the
// exact first-order marginal of their relative pose.
#include "slam/common/se3.h"

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace regolith::slam {

class OdometryChain {
 public:
  /// True when from → to extends the chain: the chain is empty, or `from` is its last node and
  /// `to` is not in it yet.
  bool Extends(int64_t from, int64_t to) const;
  /// Appends the edge from → to with its measurement and covariance. Requires Extends(from, to).
  void Append(int64_t from, int64_t to, int edge_id, const UncertainPose& T_from_to);
  /// Position of a node along the chain, or nullopt when it is not on it.
  std::optional<size_t> Position(int64_t node) const;
  int64_t NodeAt(size_t position) const { return nodes_.at(position); }
  size_t num_nodes() const { return nodes_.size(); }
  /// Edge id of the chain edge from position p to p + 1.
  int EdgeAt(size_t position) const { return edge_ids_.at(position); }
  /// T_a_b and its covariance composed from the edges between positions a ≤ b.
  UncertainPose Compose(size_t a, size_t b) const;

 private:
  std::vector<int64_t> nodes_;
  std::vector<int> edge_ids_;
  std::unordered_map<int64_t, size_t> position_;
  std::vector<std::vector<UncertainPose>> levels_;  ///< levels_[l][m]: edges [m·2^l, (m+1)·2^l)
};

}  // namespace regolith::slam
