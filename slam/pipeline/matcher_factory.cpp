#include "slam/pipeline/matcher_factory.h"

#include <stdexcept>

#include "slam/loop/match3d/match3d_matcher.h"
#include "slam/loop/matchkf/matchkf.h"

namespace regolith::slam {

std::vector<std::string> StrategyModalities(MatchingStrategy strategy) {
  switch (strategy) {
    case MatchingStrategy::kNone: return {};
    case MatchingStrategy::k3d: return {"3d"};
    case MatchingStrategy::kKf: return {"kf"};
    case MatchingStrategy::kBoth: return {"3d", "kf"};
  }
  return {};
}

std::unique_ptr<LoopMatcher> MakeMatcher(const std::string& modality, const PipelineConfig& config,
                                         MatcherCaches* caches) {
  // One line per matcher.
  if (modality == "3d") return MakeMatch3dMatcher(config.match3d, caches->Get<Match3dFeatureCache>("3d"));
  if (modality == "kf") return MakeKfMatcher(config.matchkf, caches->Get<KeyframeBowCache>("kf"));
  throw std::invalid_argument("matching modality '" + modality + "' is not one of 3d, kf");
}

std::vector<std::unique_ptr<LoopMatcher>> MakeMatchers(const PipelineConfig& config, MatcherCaches* caches) {
  MatcherCaches local;
  MatcherCaches* shared = caches ? caches : &local;
  std::vector<std::unique_ptr<LoopMatcher>> matchers;
  for (const std::string& modality : StrategyModalities(config.matching)) {
    matchers.push_back(MakeMatcher(modality, config, shared));
  }
  return matchers;
}

}  // namespace regolith::slam
