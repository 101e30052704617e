#pragma once
// Test helper: clustered random ORB-like descriptors (a centre per "landmark", samples with a
// few flipped bits), so that a vocabulary has structure to find. Fixed seeds.
#include <random>
#include <vector>

#include "slam/loop/bow/descriptor.h"

namespace regolith::slam::bow::testing {

inline Descriptor RandomDescriptor(std::mt19937_64& rng) { return {rng(), rng(), rng(), rng()}; }

inline Descriptor Perturbed(const Descriptor& d, int flips, std::mt19937_64& rng) {
  Descriptor out = d;
  for (int i = 0; i < flips; ++i) {
    const int bit = static_cast<int>(rng() % 256);
    out[static_cast<size_t>(bit / 64)] ^= 1ull << (bit % 64);
  }
  return out;
}

/// `images` images of `per_image` descriptors, each a perturbed copy of one of `centres` centres.
inline std::vector<std::vector<Descriptor>> ClusteredImages(int images, int per_image, int centres, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Descriptor> c(static_cast<size_t>(centres));
  for (auto& d : c) d = RandomDescriptor(rng);
  std::vector<std::vector<Descriptor>> out(static_cast<size_t>(images));
  for (auto& image : out)
    for (int i = 0; i < per_image; ++i) image.push_back(Perturbed(c[rng() % c.size()], 8, rng));
  return out;
}

}  // namespace regolith::slam::bow::testing
