#pragma once
// Rocks: diameters drawn from the Golombek & Rapp (1997) cumulative fractional-area model
// F(D) = k·exp(-q(k)·D), irregular unit-diameter prototype meshes, and their placement.
#include <cstdint>
#include <functional>
#include <vector>

#include "terrain/heightfield.h"
#include "terrain/mesh.h"
#include "terrain/random.h"
#include "terrain/terrain.h"

namespace regolith::terrain {

/// q(k): Mars 1.79 + 0.152/k (Golombek & Rapp 1997); Moon 0.5648 + 0.01285/k.
double GolombekQ(double k, bool lunar);
/// F(D): fraction of the area covered by rocks of diameter ≥ D [-] (untruncated model).
double GolombekCumulativeArea(const RockConfig& config, double d);

/// Number density of rock diameters n(D) = -dF/dD / (π D²/4) [1/m² per m], integrated into a
/// table so diameters can be drawn by inverse CDF over [min_diameter_m, max_diameter_m].
class GolombekSampler {
 public:
  explicit GolombekSampler(const RockConfig& config);
  /// Expected rocks per m² with diameter in [d, max_diameter_m].
  double CountAbove(double d) const;
  /// Diameter for u in [0, 1) (inverse of the normalised cumulative count).
  double Sample(double u) const;

 private:
  std::vector<double> log_d_;       // ln D nodes, ascending
  std::vector<double> count_below_; // rocks per m² with diameter in [Dmin, D_i]
};

/// Expected number of rocks on `area_m2` with diameter in [d, max_diameter_m].
double ExpectedRockCount(const RockConfig& config, double area_m2, double d);

/// An irregular rock: icosphere displaced by 3D gradient fBm, cut by a few fracture planes,
/// flattened to height `flattening`, unit mean horizontal diameter, origin at the base centre.
Mesh MakeRockPrototype(const RockConfig& config, uint64_t seed, int index);

/// 2·prototypes meshes: shapes 0..P-1 at `subdivisions`, then the same shapes one level finer
/// (P..2P-1) for rocks of at least detailed_diameter_m, which are few but seen up close.
std::vector<Mesh> MakeRockPrototypes(const RockConfig& config, uint64_t seed);

/// One rock of the given diameter standing at (x, y) on `ground` (world height at (x, y) [m]): its
/// shape, height, orientation and albedo drawn from `rng` (in this order: prototype, height scale,
/// yaw, tilt, tilt axis, albedo), its lowest point `burial`·height below the lowest ground within
/// radius_m.
RockInstance ShapeRock(const RockConfig& config, const std::vector<Mesh>& prototypes, double diameter_m,
                       double radius_m, double x, double y, const std::function<double(double, double)>& ground,
                       Rng& rng);

/// Poisson rock field over the heightfield (centres at least a radius inside the border),
/// each partially buried: its lowest point `burial`·height below the lowest ground under it.
/// With 2·config.prototypes meshes (MakeRockPrototypes), large rocks take the finer level.
std::vector<RockInstance> PlaceRocks(const RockConfig& config, const Heightfield& height,
                                     const std::vector<Mesh>& prototypes, uint64_t seed);

}  // namespace regolith::terrain
