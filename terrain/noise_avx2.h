#pragma once
// Eight lanes of 2D gradient noise per AVX2 evaluation, chosen at run time (the build targets
// x86-64-v2): the albedo field's fBm and speckle octaves in one pass instead of two SSE passes.
#include "terrain/noise_simd.h"

namespace regolith::terrain::noise {

/// True when the CPU and OS support AVX2 (checked once).
bool HasAvx2();

/// (0 + GradientSum4(x, y, groups[0])) + GradientSum4(x, y, groups[1]) + ..., bit-identical to that
/// sum of SSE4.1 passes (same operations per lane, same order of the horizontal sums). AVX2 only:
/// call when HasAvx2().
float GradientSumGroupsAvx2(float x, float y, const Lanes4* groups, int n_groups);

}  // namespace regolith::terrain::noise
