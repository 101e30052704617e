#pragma once
// The far field (issue 14): a low-resolution terrain ring from the edge of the detailed tile out
// to the horizon, so that no view shows the edge of the world. It continues the tile's own fBm
// (same seed, wavelength and roughness, so its statistics are the preset's), adds large hills that
// grow in away from the tile, and drops with the planet's curvature.
//
// Geometry: square loops around the origin. Loop 0 is the tile's border, vertex for vertex, with
// the tile's exact heights; loop k has half-extent e_0·g^k and the same number of vertices on
// every side, so cells are about square. Consecutive loops are zipped by perimeter parameter
// (every loop has a vertex on each corner), so the ring shares the tile's border edges and no
// crack can open at the seam.
#include <cstddef>
#include <cstdint>
#include <string>

#include "terrain/config_fields.h"
#include "terrain/heightfield.h"
#include "terrain/mesh.h"
#include "terrain/micro_relief.h"

namespace regolith::terrain {

struct FarFieldConfig {
  bool enabled = false;             ///< the presets with an open horizon turn it on
  double extent_m = 2500.0;         ///< half side of the square the ring fills, centred on the origin [m]
  double growth = 1.03;             ///< ratio of successive loop half-extents (cell size / distance) [-]
  double hill_relief_m = 4.0;       ///< standard deviation of the far hills [m]
  double hill_wavelength_m = 400.0; ///< wavelength of the coarsest hill octave [m]
  double fade_m = 40.0;             ///< the hills grow in over this distance from the tile's edge [m]
  double planet_radius_m = 6.371e6; ///< the surface drops by r²/2R with distance r; 0 = flat [m]
  double rock_band_m = 30.0;        ///< the tile's rock field goes on this far beyond its edge; 0 = none [m]
  double rock_min_diameter_per_m = 0.01;  ///< beyond the edge, no rock smaller than this × its distance [m/m]
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Flag("enabled", enabled, "render a low-resolution terrain ring beyond the tile, out to the horizon");
    v.Num("extent_m", extent_m, "m", Bound::OpenClosed(0.0, 1e5), "half side of the square the ring fills (> half the tile size, <= 100 km)");
    v.Num("growth", growth, "-", Bound::Closed(1.005, 1.5), "ratio of successive ring loop half-extents (cell size / distance)");
    v.Num("hill_relief_m", hill_relief_m, "m", Bound::NonNegative(), "standard deviation of the far hills");
    v.Num("hill_wavelength_m", hill_wavelength_m, "m", Bound::Positive(), "wavelength of the coarsest hill octave");
    v.Num("fade_m", fade_m, "m", Bound::Positive(), "the hills grow in over this distance from the tile's edge");
    v.Num("planet_radius_m", planet_radius_m, "m", Bound::NonNegative(), "curvature drop r^2/2R with distance r; 0 = flat");
    v.Num("rock_band_m", rock_band_m, "m", Bound::Closed(0.0, 1000.0), "the tile's rock field goes on this far beyond its edge (0 = no rocks on the ring)");
    v.Num("rock_min_diameter_per_m", rock_min_diameter_per_m, "m/m", Bound::Closed(0.0, 1.0), "beyond the tile's edge, no rock smaller than this times its distance from the edge");
  }
  bool IsValid(std::string* why) const { return config::Validate(*this, why); }  ///< extent vs tile: TerrainConfig
};

/// The number of the ring's first vertices that are the tile's border loop (4 (nx - 1)).
inline size_t FarFieldBorderVertices(const Heightfield& tile) { return 4 * static_cast<size_t>(tile.nx - 1); }

/// The ring around `tile` (its border loop first, counter-clockwise seen from above). `relief` is
/// the tile's fBm (MakeFbmRelief); the hills draw their own seed from `seed`. Empty when the
/// extent does not reach beyond the tile. Throws std::invalid_argument for a non-square tile.
Mesh MakeFarField(const Heightfield& tile, const FbmRelief& relief, const FarFieldConfig& config, uint64_t seed);

}  // namespace regolith::terrain
