#pragma once
// The per-submap features of the 3D matcher, computed once per closed submap and shared
// (std::shared_ptr) by every Match3dMatcher that is given the same cache: `regolith run` feeds
// several strategies' back ends the same submaps, and CSHOT is the expensive part.
#include <map>
#include <memory>
#include <string>

#include "slam/loop/match3d/submap_features.h"
#include "slam/submap/submap.h"

namespace regolith::slam {

class Match3dFeatureCache {
 public:
  /// The features of `submap` computed with `config` (its `features` block, ICP voxel and
  /// seed): computed now unless an identical submap (same id, time span and cloud size) was
  /// seen before. Every caller must pass the same feature settings (std::logic_error if not:
  /// shared features computed with other settings would be silently wrong).
  SubmapFeaturesPtr Get(const Submap& submap, const Match3dConfig& config);
  /// Stored features of submap `id`, or nullptr.
  SubmapFeaturesPtr Find(int id) const;
  /// How many times features were computed (for tests of the sharing).
  int computed() const { return computed_; }

 private:
  struct Entry {
    int64_t first_t_ns = 0;
    int64_t last_t_ns = 0;
    SubmapFeaturesPtr features;
  };
  std::string settings_;  ///< the feature settings of the first Get, as "name=value;..."
  std::map<int, Entry> entries_;
  int computed_ = 0;
};

}  // namespace regolith::slam
