#pragma once
// Deterministic random streams of the SLAM core (DESIGN.md §3 determinism): every draw comes
// from a generator seeded from (seed, stream name, index), with its own distributions so that
// results do not depend on the std library. The simulator's streams live in terrain/random.h
// (slam/ never includes terrain/); this is the SLAM layer's one copy.
#include <cmath>
#include <cstdint>
#include <string_view>

namespace regolith::slam {

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
constexpr uint64_t MixBits(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
inline constexpr uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;  ///< SplitMix64 increment
/// One SplitMix64 step from state x: MixBits(x + γ).
constexpr uint64_t SplitMix64(uint64_t x) { return MixBits(x + kGoldenGamma); }

/// FNV-1a of a stream name, so streams are named in code ("simulated_odometry", ...).
constexpr uint64_t StreamId(std::string_view name) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : name) h = (h ^ static_cast<uint8_t>(c)) * 0x100000001b3ULL;
  return h;
}

/// SplitMix64 generator of the stream (seed, name, index).
class StreamRng {
 public:
  StreamRng(uint64_t seed, std::string_view stream, uint64_t index)
      : state_(MixBits(MixBits(seed ^ StreamId(stream)) + index)) {}
  uint64_t Next() { return MixBits(state_ += kGoldenGamma); }
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Standard normal (Box–Muller).
  double Normal() {
    const double u1 = 1.0 - Uniform(), u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  uint64_t state_ = 0;
};

}  // namespace regolith::slam
