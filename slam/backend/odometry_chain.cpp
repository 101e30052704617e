#include "slam/backend/odometry_chain.h"

#include <stdexcept>
#include <string>

namespace regolith::slam {

bool OdometryChain::Extends(int64_t from, int64_t to) const {
  if (from == to) return false;
  if (nodes_.empty()) return true;
  return nodes_.back() == from && !position_.count(to);
}

void OdometryChain::Append(int64_t from, int64_t to, int edge_id, const UncertainPose& T_from_to) {
  if (!Extends(from, to))
    throw std::logic_error("OdometryChain: edge " + std::to_string(from) + "→" + std::to_string(to) +
                           " does not extend the chain");
  if (nodes_.empty()) {
    position_[from] = 0;
    nodes_.push_back(from);
  }
  position_[to] = nodes_.size();
  nodes_.push_back(to);
  edge_ids_.push_back(edge_id);
  if (levels_.empty()) levels_.emplace_back();
  levels_[0].push_back(T_from_to);
  for (size_t l = 1; levels_[l - 1].size() % 2 == 0; ++l) {  // a block of 2^l edges completed
    if (levels_.size() <= l) levels_.emplace_back();
    const auto& below = levels_[l - 1];
    levels_[l].push_back(slam::Compose(below[below.size() - 2], below.back()));
  }
}

std::optional<size_t> OdometryChain::Position(int64_t node) const {
  const auto it = position_.find(node);
  if (it == position_.end()) return std::nullopt;
  return it->second;
}

UncertainPose OdometryChain::Compose(size_t a, size_t b) const {
  if (a > b || b >= nodes_.size())
    throw std::out_of_range("OdometryChain::Compose: stretch [" + std::to_string(a) + ", " + std::to_string(b) +
                            ") outside a chain of " + std::to_string(nodes_.size()) + " nodes");
  UncertainPose out;  // identity, zero covariance
  for (size_t i = a; i < b;) {
    size_t l = 0;  // the largest aligned block starting at i that fits in [i, b) and exists
    while (l + 1 < levels_.size() && i % (size_t{2} << l) == 0 && i + (size_t{2} << l) <= b &&
           (i >> (l + 1)) < levels_[l + 1].size())
      ++l;
    out = slam::Compose(out, levels_[l][i >> l]);
    i += size_t{1} << l;
  }
  return out;
}

}  // namespace regolith::slam
