#pragma once
// A BoW image database (DBoW2's TemplatedDatabase): an inverted index (word → entries with
// that word and its weight) answers queries touching only the entries that share a word; a
// direct index (per entry, features grouped by vocabulary node at one level) narrows feature
// matching to features under the same node.
#include <cstdint>
#include <memory>
#include <vector>

#include "slam/loop/bow/vocabulary.h"

namespace regolith::slam::bow {

struct QueryResult {
  uint32_t entry = 0;  ///< id returned by Add
  double score = 0.0;  ///< L1 score [0, 1]
};

class Database {
 public:
  /// `direct_level`: tree level of the direct index (0 = root, i.e. one group of all features).
  explicit Database(std::shared_ptr<const Vocabulary> vocabulary, int direct_level = 2);

  /// Transforms one image's features and adds it; returns its entry id (0, 1, ...).
  uint32_t Add(const std::vector<Descriptor>& features);
  /// Adds an already transformed image (an L1-normalised vector from this vocabulary).
  uint32_t Add(BowVector vector, FeatureVector direct);
  /// The `max_results` entries with the highest L1 score against `query` (L1-normalised),
  /// best first, ties by entry id. Entries sharing no word with it score 0 and are left out.
  std::vector<QueryResult> Query(const BowVector& query, size_t max_results) const;

  size_t size() const { return vectors_.size(); }
  const BowVector& Vector(uint32_t entry) const { return vectors_.at(entry); }
  const FeatureVector& Direct(uint32_t entry) const { return direct_.at(entry); }
  const Vocabulary& vocabulary() const { return *vocabulary_; }
  int direct_level() const { return direct_level_; }

 private:
  struct Posting {
    uint32_t entry;
    double weight;
  };
  std::shared_ptr<const Vocabulary> vocabulary_;
  int direct_level_;
  std::vector<std::vector<Posting>> inverted_;  ///< per word
  std::vector<BowVector> vectors_;
  std::vector<FeatureVector> direct_;
};

}  // namespace regolith::slam::bow
