#pragma once
// The one place where a matching strategy becomes LoopMatcher objects (PipelineConfig::matching
// is the single source of which matchers run). Each matcher adds one line to MakeMatcher in
// matcher_factory.cpp; a modality without an implementation throws a clear error.
//
// Several back ends fed the same submaps (`regolith run`: one per strategy) pass the same
// MatcherCaches, so per-submap features (normals, descriptors, BoW vectors) are computed once
// per modality, not once per strategy: a matcher takes its cache as
// `caches->Get<Match3DCache>("3d")` (created on first use, shared afterwards).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "slam/loop/loop_matcher.h"
#include "slam/pipeline/pipeline_config.h"

namespace regolith::slam {

class MatcherCaches {
 public:
  /// The cache named `name`, default-constructed on first use. The same name must always be
  /// asked with the same type.
  template <class T>
  std::shared_ptr<T> Get(const std::string& name) {
    std::shared_ptr<void>& slot = caches_[name];
    if (!slot) slot = std::make_shared<T>();
    return std::static_pointer_cast<T>(slot);
  }

 private:
  std::map<std::string, std::shared_ptr<void>> caches_;
};

/// The modalities a strategy runs, in order: none -> {}, 3d -> {3d}, kf -> {kf}, both -> {3d, kf}.
std::vector<std::string> StrategyModalities(MatchingStrategy strategy);
/// The matcher of one modality ("3d" | "kf") configured from `config`; throws
/// std::invalid_argument naming the modality when it is not implemented.
std::unique_ptr<LoopMatcher> MakeMatcher(const std::string& modality, const PipelineConfig& config,
                                         MatcherCaches* caches);
/// The matchers of config.matching. `caches` may be null (a private set is used).
std::vector<std::unique_ptr<LoopMatcher>> MakeMatchers(const PipelineConfig& config, MatcherCaches* caches = nullptr);

}  // namespace regolith::slam
