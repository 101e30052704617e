#pragma once
// BoW vectors and the DBoW2 L1 score (Nistér & Stewénius; Gálvez-López & Tardós, DBoW2).
#include <cstdint>
#include <utility>
#include <vector>

namespace regolith::slam::bow {

/// (word id, weight) sorted by word id; L1-normalised by Vocabulary::Transform.
using BowVector = std::vector<std::pair<uint32_t, double>>;
/// The direct index of one image: (vocabulary node at the direct-index level, indices of the
/// features below it), sorted by node id. Features under the same node are match candidates.
using FeatureVector = std::vector<std::pair<uint32_t, std::vector<uint32_t>>>;

/// s = 1 − ½‖v/|v| − w/|w|‖₁ ∈ [0, 1]: 1 for equal vectors, 0 for disjoint ones. Computed over
/// the common words only: for L1-unit vectors ‖v − w‖₁ = 2 + Σ_common (|vᵢ − wᵢ| − |vᵢ| − |wᵢ|).
double L1Score(const BowVector& v, const BowVector& w);

/// Divides by Σ|wᵢ| (no-op for an empty or all-zero vector).
void NormalizeL1(BowVector* v);

}  // namespace regolith::slam::bow
