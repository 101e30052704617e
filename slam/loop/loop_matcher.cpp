#include "slam/loop/loop_matcher.h"

#include <stdexcept>

namespace regolith::slam {

MatchingStrategy ParseMatchingStrategy(const std::string& name) {
  if (name == "none") return MatchingStrategy::kNone;
  if (name == "3d") return MatchingStrategy::k3d;
  if (name == "kf") return MatchingStrategy::kKf;
  if (name == "both") return MatchingStrategy::kBoth;
  throw std::invalid_argument("matching: '" + name + "' is not one of none, 3d, kf, both");
}

std::string ToString(MatchingStrategy strategy) {
  switch (strategy) {
    case MatchingStrategy::kNone: return "none";
    case MatchingStrategy::k3d: return "3d";
    case MatchingStrategy::kKf: return "kf";
    case MatchingStrategy::kBoth: return "both";
  }
  return "none";
}

}  // namespace regolith::slam
