#include "slam/loop/bow/database.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace regolith::slam::bow {

Database::Database(std::shared_ptr<const Vocabulary> vocabulary, int direct_level)
    : vocabulary_(std::move(vocabulary)), direct_level_(direct_level) {
  if (!vocabulary_) throw std::invalid_argument("bow::Database: no vocabulary");
  if (direct_level < 0 || direct_level > vocabulary_->levels())
    throw std::invalid_argument("bow::Database: direct_level " + std::to_string(direct_level) + " must be in [0, " +
                                std::to_string(vocabulary_->levels()) + "]");
  inverted_.resize(vocabulary_->NumWords());
}

uint32_t Database::Add(const std::vector<Descriptor>& features) {
  FeatureVector direct;
  BowVector v = vocabulary_->Transform(features, &direct, direct_level_);
  return Add(std::move(v), std::move(direct));
}

uint32_t Database::Add(BowVector vector, FeatureVector direct) {
  const uint32_t entry = static_cast<uint32_t>(vectors_.size());
  for (const auto& [word, weight] : vector) {
    if (word >= inverted_.size()) throw std::invalid_argument("bow::Database: word " + std::to_string(word) + " out of range");
    inverted_[word].push_back({entry, weight});
  }
  vectors_.push_back(std::move(vector));
  direct_.push_back(std::move(direct));
  return entry;
}

// DBoW2's L1 query: for unit vectors, s = −½ Σ_common (|qᵢ − wᵢ| − |qᵢ| − |wᵢ|), accumulated
// per entry over the inverted lists of the query's words.
std::vector<QueryResult> Database::Query(const BowVector& query, size_t max_results) const {
  std::vector<double> accumulated(vectors_.size(), 0.0);
  std::vector<uint32_t> touched;
  for (const auto& [word, q] : query) {
    if (word >= inverted_.size()) continue;
    for (const Posting& p : inverted_[word]) {
      if (accumulated[p.entry] == 0.0) touched.push_back(p.entry);
      accumulated[p.entry] += std::abs(q - p.weight) - std::abs(q) - std::abs(p.weight);
    }
  }
  std::vector<QueryResult> results;
  results.reserve(touched.size());
  for (uint32_t e : touched) results.push_back({e, -0.5 * accumulated[e]});
  const size_t n = std::min(max_results, results.size());
  auto better = [](const QueryResult& a, const QueryResult& b) {
    return a.score != b.score ? a.score > b.score : a.entry < b.entry;
  };
  std::partial_sort(results.begin(), results.begin() + static_cast<std::ptrdiff_t>(n), results.end(), better);
  results.resize(n);
  return results;
}

}  // namespace regolith::slam::bow
