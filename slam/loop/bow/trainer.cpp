#include "slam/loop/bow/trainer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/utility.hpp>
#include <random>
#include <stdexcept>

namespace regolith::slam::bow {
namespace {

struct Cluster {
  Descriptor centre{};
  std::vector<uint32_t> members;  ///< indices into the flattened training descriptors
};

struct PendingNode {
  uint32_t node = 0;
  std::vector<uint32_t> members;
};

uint64_t SplitMix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// k-means++ seeding: the first centre uniformly, each next one with probability ∝ D², D the
// Hamming distance to the nearest centre chosen so far. Stops early when all points coincide.
std::vector<Descriptor> SeedCentres(const std::vector<Descriptor>& all, const std::vector<uint32_t>& members, int k,
                                    std::mt19937_64& rng) {
  std::vector<Descriptor> centres{all[members[std::uniform_int_distribution<size_t>(0, members.size() - 1)(rng)]]};
  std::vector<double> d2(members.size());
  for (size_t i = 0; i < members.size(); ++i) d2[i] = std::pow(Hamming(all[members[i]], centres[0]), 2);
  while (static_cast<int>(centres.size()) < k) {
    double total = 0.0;
    for (double d : d2) total += d;
    if (total <= 0.0) break;
    double pick = std::uniform_real_distribution<double>(0.0, total)(rng);
    size_t chosen = members.size() - 1;
    for (size_t i = 0; i < members.size(); ++i) {
      if ((pick -= d2[i]) <= 0.0 && d2[i] > 0.0) {
        chosen = i;
        break;
      }
    }
    centres.push_back(all[members[chosen]]);
    for (size_t i = 0; i < members.size(); ++i)
      d2[i] = std::min(d2[i], std::pow(Hamming(all[members[i]], centres.back()), 2));
  }
  return centres;
}

// One node's k-means (Lloyd iterations with majority-bit centres); ≤ k members are one
// cluster each, as DBoW2 does. Empty clusters are dropped.
std::vector<Cluster> KMeans(const std::vector<Descriptor>& all, const std::vector<uint32_t>& members, int k,
                            int max_iterations, uint64_t stream) {
  std::vector<Cluster> clusters;
  if (static_cast<int>(members.size()) <= k) {
    for (uint32_t m : members) clusters.push_back({all[m], {m}});
    return clusters;
  }
  std::mt19937_64 rng(SplitMix(stream));
  std::vector<Descriptor> centres = SeedCentres(all, members, k, rng);
  std::vector<int> assignment(members.size(), -1);
  for (int it = 0; it < max_iterations; ++it) {
    bool changed = false;
    for (size_t i = 0; i < members.size(); ++i) {
      int best = 0, best_distance = std::numeric_limits<int>::max();
      for (size_t c = 0; c < centres.size(); ++c) {
        const int d = Hamming(all[members[i]], centres[c]);
        if (d < best_distance) best_distance = d, best = static_cast<int>(c);
      }
      changed = changed || assignment[i] != best;
      assignment[i] = best;
    }
    if (!changed) break;
    std::vector<std::vector<const Descriptor*>> groups(centres.size());
    for (size_t i = 0; i < members.size(); ++i) groups[static_cast<size_t>(assignment[i])].push_back(&all[members[i]]);
    for (size_t c = 0; c < centres.size(); ++c)
      if (!groups[c].empty()) centres[c] = MajorityBits(groups[c]);
  }
  clusters.resize(centres.size());
  for (size_t c = 0; c < centres.size(); ++c) clusters[c].centre = centres[c];
  for (size_t i = 0; i < members.size(); ++i) clusters[static_cast<size_t>(assignment[i])].members.push_back(members[i]);
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(), [](const Cluster& c) { return c.members.empty(); }),
                 clusters.end());
  return clusters;
}

Weighting ParseWeighting(const std::string& name) {
  if (name == "tf-idf") return Weighting::kTfIdf;
  if (name == "tf") return Weighting::kTf;
  if (name == "idf") return Weighting::kIdf;
  return Weighting::kBinary;
}

}  // namespace

Vocabulary TrainVocabulary(const std::vector<std::vector<Descriptor>>& images, const TrainerConfig& config,
                           const std::function<void(int, int)>& progress) {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument("vocabulary trainer: " + why);
  std::vector<Descriptor> all;
  for (const auto& image : images) all.insert(all.end(), image.begin(), image.end());
  if (static_cast<int>(all.size()) <= config.k)
    throw std::invalid_argument("vocabulary trainer: " + std::to_string(all.size()) +
                                " descriptors, need more than k = " + std::to_string(config.k));
  std::vector<VocabularyNode> nodes(1);
  std::vector<PendingNode> pending(1);
  pending[0].members.resize(all.size());
  for (uint32_t i = 0; i < all.size(); ++i) pending[0].members[i] = i;
  // Breadth first: the nodes of one level cluster in parallel, each with its own stream, and
  // are numbered in a fixed order afterwards, so the tree does not depend on the scheduling.
  for (int level = 1; level <= config.levels && !pending.empty(); ++level) {
    std::vector<std::vector<Cluster>> clustered(pending.size());
    cv::parallel_for_(cv::Range(0, static_cast<int>(pending.size())), [&](const cv::Range& r) {
      for (int i = r.start; i < r.end; ++i) {
        const PendingNode& p = pending[static_cast<size_t>(i)];
        clustered[static_cast<size_t>(i)] =
            KMeans(all, p.members, config.k, config.max_iterations, config.seed * 0x100000001B3ull + p.node);
      }
    });
    std::vector<PendingNode> next;
    for (size_t i = 0; i < pending.size(); ++i) {
      for (Cluster& c : clustered[i]) {
        VocabularyNode node;
        node.parent = pending[i].node;
        node.descriptor = c.centre;
        node.is_leaf = level == config.levels || c.members.size() <= 1;
        nodes.push_back(node);
        if (!node.is_leaf) next.push_back({static_cast<uint32_t>(nodes.size() - 1), std::move(c.members)});
      }
    }
    pending = std::move(next);
    if (progress) progress(level, config.levels);
  }
  Vocabulary vocabulary(config.k, config.levels, ParseWeighting(config.weighting), Scoring::kL1, std::move(nodes));
  SetWordWeights(images, &vocabulary);
  return vocabulary;
}

void SetWordWeights(const std::vector<std::vector<Descriptor>>& images, Vocabulary* vocabulary) {
  const bool idf = vocabulary->weighting() == Weighting::kTfIdf || vocabulary->weighting() == Weighting::kIdf;
  std::vector<uint32_t> containing(vocabulary->NumWords(), 0);
  std::vector<uint32_t> last_image(vocabulary->NumWords(), std::numeric_limits<uint32_t>::max());
  for (uint32_t i = 0; i < images.size(); ++i) {
    for (const Descriptor& d : images[i]) {
      const uint32_t word = vocabulary->WordOf(d);
      if (last_image[word] != i) ++containing[word], last_image[word] = i;
    }
  }
  const double n = static_cast<double>(images.size());
  for (uint32_t w = 0; w < vocabulary->NumWords(); ++w) {
    // DBoW2: a word no training image reaches keeps weight 0 and never counts.
    const float weight = containing[w] == 0 ? 0.0f : idf ? static_cast<float>(std::log(n / containing[w])) : 1.0f;
    vocabulary->SetWordWeight(w, weight);
  }
}

}  // namespace regolith::slam::bow
