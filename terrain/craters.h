#pragma once
// Impact craters: a population drawn from the cumulative size-frequency distribution
// N(>D) = c·D^-b per m², and the fresh simple-crater profile stamped into the heightfield.
#include <cstdint>
#include <vector>

#include "terrain/heightfield.h"
#include "terrain/terrain.h"

namespace regolith::terrain {

/// Ejecta blankets are cut off at this many crater radii from the centre [-].
constexpr double kEjectaExtentRadii = 3.0;

/// Height of a fresh simple crater relative to the pre-impact surface, divided by its diameter,
/// at normalised radius x = r / R. Parabolic bowl inside (Melosh 1989, §8.2: simple craters
/// are near-paraboloids with depth ≈ 0.1–0.2 D measured from the rim crest), rim crest of height
/// rim_ratio·D at x = 1, ejecta thinning as x^-3 (McGetchin et al. 1973), tapered to 0 at x = 3.
double CraterProfile(double x, double depth_ratio, double rim_ratio);

/// Expected number of craters with diameter in [d, max_diameter] on `area_m2` (the truncated SFD).
double ExpectedCraterCount(const CraterConfig& config, double area_m2, double d);

/// Poisson-distributed population with centres uniform in [x0, x1] × [y0, y1]; deterministic in seed.
std::vector<Crater> SampleCraters(const CraterConfig& config, double x0, double y0, double x1,
                                  double y1, uint64_t seed);

/// Adds every crater's profile (scaled by its freshness) to the heights; parallel over rows,
/// summation order per cell fixed by the crater order, so the result is thread-independent.
void ApplyCraters(const std::vector<Crater>& craters, const CraterConfig& config, Heightfield* height);

/// Craters on the far-field ring (far_field.h) beyond the square tile `tile`: the tile's own
/// craters where their ejecta reach past its edge, and a population of the ring's own (seeded
/// from `seed`) wherever the ring's cells (growth − 1 times the distance) resolve a crater by four
/// cells or more, kept clear of the tile by their ejecta reach, so the seam stays continuous. The
/// ring's border loop (the tile's own vertices) is left as it is.
void ApplyCratersToFarField(const std::vector<Crater>& tile_craters, const CraterConfig& config,
                            const Heightfield& tile, double growth, uint64_t seed, Mesh* ring);

}  // namespace regolith::terrain
