#pragma once
// Deterministic random streams: every draw comes from a generator seeded from
// (terrain seed, stream name, index) (DESIGN.md §3 determinism), independent of thread order.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "terrain/noise.h"

namespace regolith::terrain {

/// FNV-1a of a stream name, so streams are named in code ("craters", "rocks", ...).
constexpr uint64_t StreamId(std::string_view name) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : name) h = (h ^ static_cast<uint8_t>(c)) * 0x100000001b3ULL;
  return h;
}

/// SplitMix64 generator; its own distributions so results do not depend on the std library.
class Rng {
 public:
  Rng(uint64_t seed, std::string_view stream, uint64_t index = 0)
      : state_(noise::Mix64(noise::Mix64(seed ^ StreamId(stream)) + index)) {}
  uint64_t Next() { return noise::Mix64(state_ += 0x9e3779b97f4a7c15ULL); }
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal (Box–Muller).
  double Normal() {
    const double u1 = 1.0 - Uniform(), u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  /// Poisson count of mean `mean` (Knuth for small means, rounded normal approximation above 500).
  int64_t Poisson(double mean) {
    if (mean <= 0.0) return 0;
    if (mean > 500.0) return std::max<int64_t>(0, std::llround(mean + std::sqrt(mean) * Normal()));
    const double limit = std::exp(-mean);
    int64_t k = 0;
    for (double p = Uniform(); p > limit; p *= Uniform()) ++k;
    return k;
  }

 private:
  uint64_t state_;
};

}  // namespace regolith::terrain
