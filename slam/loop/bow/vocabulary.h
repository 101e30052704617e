#pragma once
// A DBoW2-style vocabulary tree (DESIGN.md §4 loop/bow): k children per node, at most L levels
// below the root, leaves are the words. A descriptor's word is the leaf reached by descending
// from the root to the nearest child (Hamming) at every level. Node 0 is the root; every node's
// parent has a smaller index (the DBoW2 text format's order), so a node table is a tree.
#include <cstdint>
#include <string>
#include <vector>

#include "slam/loop/bow/bow_vector.h"
#include "slam/loop/bow/descriptor.h"

namespace regolith::slam::bow {

/// DBoW2's codes (WeightingType, ScoringType), as written in both file formats.
enum class Weighting : int { kTfIdf = 0, kTf = 1, kIdf = 2, kBinary = 3 };
enum class Scoring : int { kL1 = 0, kL2 = 1, kChiSquare = 2, kKl = 3, kBhattacharyya = 4, kDotProduct = 5 };
std::string ToString(Weighting weighting);

struct VocabularyNode {
  uint32_t parent = 0;        ///< index of the parent node (the root's is 0)
  bool is_leaf = false;       ///< a word
  float weight = 0.0f;        ///< word weight (IDF for TF-IDF) [-]; 0 for inner nodes
  Descriptor descriptor{};    ///< cluster centre (majority bits)
};

class Vocabulary {
 public:
  /// Checks the table fits k and L (every node ≤ k children, ≤ L levels deep, leaves exactly
  /// the childless nodes, parents before children) and that scoring is L1; throws
  /// std::invalid_argument saying what does not fit otherwise.
  Vocabulary(int k, int levels, Weighting weighting, Scoring scoring, std::vector<VocabularyNode> nodes);

  int k() const { return k_; }
  int levels() const { return levels_; }
  Weighting weighting() const { return weighting_; }
  Scoring scoring() const { return scoring_; }
  size_t NumNodes() const { return nodes_.size(); }
  size_t NumWords() const { return word_node_.size(); }
  const std::vector<VocabularyNode>& nodes() const { return nodes_; }
  uint32_t WordNode(uint32_t word) const { return word_node_[word]; }
  int NodeLevel(uint32_t node) const { return level_[node]; }

  /// The word of `d`; with `node_at_level`, also the ancestor of that leaf at `level` (0 = root;
  /// a leaf shallower than `level` is its own ancestor).
  uint32_t WordOf(const Descriptor& d, int level = 0, uint32_t* node_at_level = nullptr) const;
  /// The L1-normalised BoW vector of one image's features (DBoW2 weighting semantics: TF-IDF/TF
  /// accumulate the word weight per occurrence, IDF/binary once), and optionally its direct
  /// index at `direct_level`.
  BowVector Transform(const std::vector<Descriptor>& features, FeatureVector* direct = nullptr,
                      int direct_level = 0) const;
  /// WordOf for n descriptors at once: words[i] (and nodes_at_level[i] when not null). The
  /// descents are interleaved so that each level's child blocks are prefetched for the whole
  /// batch before any is compared: the tree does not fit the cache, and this hides the misses.
  void WordsOf(const Descriptor* d, size_t n, int level, uint32_t* words, uint32_t* nodes_at_level) const;
  /// Sets a word's weight (the trainer's IDF pass).
  void SetWordWeight(uint32_t word, float weight) { nodes_[word_node_[word]].weight = weight; }

 private:
  int k_;
  int levels_;
  Weighting weighting_;
  Scoring scoring_;
  std::vector<VocabularyNode> nodes_;
  std::vector<uint32_t> child_begin_;  ///< CSR: children of node n are children_[begin[n], begin[n+1])
  std::vector<uint32_t> children_;
  std::vector<Descriptor> child_descriptors_;  ///< parallel to children_: siblings contiguous in memory
  std::vector<int32_t> node_word_;     ///< word id of a leaf, −1 for inner nodes
  std::vector<uint32_t> word_node_;    ///< node of each word, in node order (DBoW2's word ids)
  std::vector<uint8_t> level_;
};

}  // namespace regolith::slam::bow
