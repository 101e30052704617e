#include "slam/loop/matchkf/keyframe_bow_cache.h"

#include <stdexcept>

#include "slam/loop/bow/vocabulary_io.h"

namespace regolith::slam {

std::string DefaultVocabularyPath() { return REGOLITH_DEFAULT_VOCABULARY; }

void KeyframeBowCache::Configure(const std::string& file, int direct_index_level) {
  const std::string path = file.empty() ? DefaultVocabularyPath() : file;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (vocabulary_) {
      if (path != name_ || direct_index_level != direct_level_)
        throw std::invalid_argument("keyframe BoW cache: already configured with " + name_ + " at level " +
                                    std::to_string(direct_level_) + ", asked for " + path + " at level " +
                                    std::to_string(direct_index_level));
      return;
    }
  }
  Configure(std::make_shared<const bow::Vocabulary>(bow::LoadVocabulary(path)), path, direct_index_level);
}

void KeyframeBowCache::Configure(std::shared_ptr<const bow::Vocabulary> vocabulary, const std::string& name,
                                 int direct_index_level) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (vocabulary_) {
    if (vocabulary != vocabulary_ && name != name_)
      throw std::invalid_argument("keyframe BoW cache: already configured with " + name_);
    return;
  }
  if (!vocabulary) throw std::invalid_argument("keyframe BoW cache: no vocabulary");
  if (direct_index_level < 0 || direct_index_level > vocabulary->levels())
    throw std::invalid_argument("matchkf.direct_index_level: " + std::to_string(direct_index_level) +
                                " must be in [0, " + std::to_string(vocabulary->levels()) + "] for " + name);
  vocabulary_ = std::move(vocabulary);
  name_ = name;
  direct_level_ = direct_index_level;
}

void KeyframeBowCache::AddSubmap(const Submap& submap) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!vocabulary_) throw std::logic_error("keyframe BoW cache: AddSubmap before Configure");
  for (const Keyframe& kf : submap.keyframes) {
    if (keyframes_.count(kf.id)) continue;
    auto words = std::make_shared<KeyframeBow>();
    words->descriptors = bow::FromMat(kf.descriptors);
    words->bow = vocabulary_->Transform(words->descriptors, &words->direct, direct_level_);
    keyframes_[kf.id] = std::move(words);
    ++transforms_;
  }
}

std::shared_ptr<const KeyframeBow> KeyframeBowCache::Get(int keyframe_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = keyframes_.find(keyframe_id);
  if (it == keyframes_.end())
    throw std::logic_error("keyframe BoW cache: keyframe " + std::to_string(keyframe_id) +
                           " was never added (OnSubmapClosed not called for its submap)");
  return it->second;
}

int KeyframeBowCache::transforms() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return transforms_;
}

const bow::Vocabulary& KeyframeBowCache::vocabulary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!vocabulary_) throw std::logic_error("keyframe BoW cache: not configured");
  return *vocabulary_;
}

}  // namespace regolith::slam
