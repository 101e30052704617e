#pragma once
// The BoW vector and direct index of every keyframe, computed once when its submap closes
// (LoopMatcher::OnSubmapClosed) and shared (std::shared_ptr) by every KF matcher fed the same
// submaps, e.g. the kf and both back ends of `regolith run`. Thread safe.
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "slam/loop/bow/vocabulary.h"
#include "slam/submap/submap.h"

namespace regolith::slam {

/// One keyframe's words.
struct KeyframeBow {
  bow::BowVector bow;                        ///< L1-normalised TF-IDF vector
  bow::FeatureVector direct;                 ///< features per node at the direct-index level
  std::vector<bow::Descriptor> descriptors;  ///< the keyframe's ORB descriptors, row order
};

/// The shipped vocabulary (data/vocabulary/, see README "Vocabulary").
std::string DefaultVocabularyPath();

class KeyframeBowCache {
 public:
  KeyframeBowCache() = default;
  /// Sets the vocabulary and direct-index level once; a second call must agree (the cache is
  /// shared). Loads `file` ("" = DefaultVocabularyPath()) on the first call; throws
  /// bow::VocabularyError naming the file, std::invalid_argument on a disagreeing call.
  void Configure(const std::string& file, int direct_index_level);
  /// Uses `vocabulary` (tests, benchmarks) instead of a file.
  void Configure(std::shared_ptr<const bow::Vocabulary> vocabulary, const std::string& name, int direct_index_level);

  /// Transforms every keyframe of `submap` not cached yet (again for the same submap: no-op).
  void AddSubmap(const Submap& submap);
  /// The cached words of keyframe `keyframe_id`; throws std::logic_error if it never closed.
  std::shared_ptr<const KeyframeBow> Get(int keyframe_id) const;
  /// How many keyframes were transformed so far (once each) [-].
  int transforms() const;
  const bow::Vocabulary& vocabulary() const;
  const std::string& vocabulary_name() const { return name_; }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const bow::Vocabulary> vocabulary_;
  std::string name_;
  int direct_level_ = -1;
  std::map<int, std::shared_ptr<const KeyframeBow>> keyframes_;
  int transforms_ = 0;
};

}  // namespace regolith::slam
