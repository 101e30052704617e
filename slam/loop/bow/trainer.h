#pragma once
// Vocabulary training (DESIGN.md §4 loop/bow): hierarchical k-means++ over 256-bit ORB
// descriptors with Hamming distance and majority-bit centroids (DBoW2's HKmeansStep), then the
// word weights from the training images (IDF = ln(N / nᵢ), nᵢ = images containing word i).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "slam/common/config_fields.h"
#include "slam/loop/bow/vocabulary.h"

namespace regolith::slam::bow {

struct TrainerConfig {
  int k = 10;                        ///< branching factor [children per node]
  int levels = 5;                    ///< tree depth below the root [levels]
  uint64_t seed = 1;                 ///< seed of the k-means++ draws [-]
  int max_iterations = 10;           ///< Lloyd iterations per node, fewer if assignments settle [-]
  std::string weighting = "tf-idf";  ///< word weighting: tf-idf, tf, idf, binary
  template <class V>
  void VisitFields(V& v) {
    v.Num("k", k, "children", config::Bound::Closed(2, 255), "branching factor");
    v.Num("levels", levels, "levels", config::Bound::Closed(1, 8), "tree depth below the root");
    v.Num("seed", seed, "-", config::Bound::NonNegative(), "seed of the k-means++ draws");
    v.Num("max_iterations", max_iterations, "-", config::Bound::Closed(1, 1000), "Lloyd iterations per node");
    v.Choice("weighting", weighting, {"tf-idf", "tf", "idf", "binary"}, "word weighting");
  }
  bool IsValid(std::string* why) const { return config::Validate(*this, why); }
};

/// `images[i]` are the descriptors of training image i. `progress(level, levels)` after each
/// level of the tree. Deterministic for a seed (every node draws from its own seeded stream).
/// Throws std::invalid_argument for an invalid config or fewer than k descriptors.
Vocabulary TrainVocabulary(const std::vector<std::vector<Descriptor>>& images, const TrainerConfig& config,
                           const std::function<void(int, int)>& progress = {});

/// Sets the word weights of `vocabulary` from `images` as its weighting says (IDF for tf-idf
/// and idf, 1 for tf and binary).
void SetWordWeights(const std::vector<std::vector<Descriptor>>& images, Vocabulary* vocabulary);

}  // namespace regolith::slam::bow
