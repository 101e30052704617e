#pragma once
// Rocks beyond the tile (issue 14): the far-field ring carries the preset's rock field out to
// `rock_band_m` beyond the tile's edge, so that the rocks do not end where the detailed tile does.
// The same Golombek size-frequency law and the same per-rock shapes as on the tile; with distance
// from the tile the smallest rock placed grows (`rock_min_diameter_per_m`), because a rock of a
// few millimetres per metre of distance covers less than a pixel from anywhere on the tile.
#include <cstdint>
#include <optional>
#include <vector>

#include "terrain/far_field.h"
#include "terrain/heightfield.h"
#include "terrain/mesh.h"
#include "terrain/terrain.h"

namespace regolith::terrain {

/// Height of a triangle mesh that is a graph over the x/y plane (the ring), by a bucket grid over
/// the triangles that reach into a rectangle. Outside the mesh or the rectangle: nullopt.
class MeshHeightQuery {
 public:
  MeshHeightQuery(const Mesh& mesh, double x0, double y0, double x1, double y1, double cell_m);
  std::optional<double> HeightAt(double x, double y) const;

 private:
  const Mesh* mesh_;
  double x0_, y0_, inv_cell_;
  int nx_, ny_;
  std::vector<std::vector<int>> buckets_;  ///< triangle indices per cell, row-major
};

/// The ring's rocks: centres beyond the tile's edge and within config.rock_band_m of it, on the
/// ring's surface (the tile's where a footprint reaches back over the seam). Empty when rocks or
/// the ring are off. Deterministic in `seed`; independent of the tile's own rocks.
std::vector<RockInstance> PlaceFarFieldRocks(const RockConfig& rocks, const FarFieldConfig& config,
                                             const Heightfield& tile, const Mesh& ring,
                                             const std::vector<Mesh>& prototypes, uint64_t seed);

}  // namespace regolith::terrain
