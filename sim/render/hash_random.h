#pragma once
// Counter-based random numbers: every draw is a pure function of (key, counter), so images do not
// depend on thread scheduling or tile order (DESIGN.md §3 determinism). The SplitMix64 mix and
// the FNV-1a stream ids are terrain's (terrain/random.h), one copy for terrain and sim.
#include <cstdint>

#include "terrain/random.h"

namespace regolith::sim {

using terrain::StreamId;
using terrain::noise::Mix64;

inline uint64_t HashCombine(uint64_t a, uint64_t b) { return Mix64(a ^ Mix64(b)); }

/// Uniform in [0, 1) from the top 24 bits.
inline float UnitFloat(uint64_t bits) { return static_cast<float>(bits >> 40) * (1.0f / 16777216.0f); }

}  // namespace regolith::sim
