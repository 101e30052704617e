#pragma once
// Counter-based random numbers: every draw is a pure function of (key, counter), so images do not
// depend on thread scheduling or tile order (DESIGN.md §3 determinism).
#include <cstdint>
#include <string>

namespace regolith::sim {

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
inline uint64_t Mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline uint64_t HashCombine(uint64_t a, uint64_t b) { return Mix64(a ^ Mix64(b)); }

/// FNV-1a of a stream name, so streams are named in code ("sensor", "sun_jitter").
inline uint64_t StreamId(const std::string& name) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  return h;
}

/// Uniform in [0, 1) from the top 24 bits.
inline float UnitFloat(uint64_t bits) { return static_cast<float>(bits >> 40) * (1.0f / 16777216.0f); }

}  // namespace regolith::sim
