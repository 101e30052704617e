#pragma once
// Writers of a generated terrain: PLY mesh (terrain + rocks + walls, world frame), single-channel
// float EXR images of height and albedo, and the rock list as CSV. Every failure to write throws
// std::runtime_error naming the path.
#include <string>
#include <vector>

#include "terrain/mesh.h"
#include "terrain/terrain.h"

namespace regolith::terrain {

/// Where a north-up grid image lies in the world: the value of pixel (col, row) belongs to the
/// grid point x = x0_m + col·spacing_m, y = y0_m − row·spacing_m (row 0 = north, columns west to
/// east). Written into the EXR header as the double attributes `regolith.x0_m`, `regolith.y0_m`,
/// `regolith.spacing_m` (and a `regolith.layout` text), and into terrain.yaml.
struct GridGeoref {
  double x0_m = 0.0;       ///< world x of column 0 (the west edge) [m]
  double y0_m = 0.0;       ///< world y of row 0 (the north edge) [m]
  double spacing_m = 0.0;  ///< grid spacing, the same along x and y [m]; 0 = not georeferenced
};
/// The georeference of HeightImage / AlbedoImage of this heightfield.
GridGeoref GeorefOf(const Heightfield& height);

/// A single-channel float image; row 0 is the top (north, largest y) as images are viewed.
struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  ///< row-major, pixels[row * width + col]
  GridGeoref georef;          ///< where it lies in the world (spacing 0 = unknown)
};

/// Terrain mesh, every rock instance transformed to the world, and the walls, as one mesh.
Mesh WorldMesh(const Terrain& terrain);

/// Binary little-endian PLY ("vertex" x,y,z float; "face" uchar-counted int indices).
void WritePly(const Mesh& mesh, const std::string& path);

/// Heights [m] on the grid, north up (image row 0 = grid row ny-1).
FloatImage HeightImage(const Heightfield& height);
/// Ground albedo sampled at each grid point (x, y, z) of the heightfield, north up.
FloatImage AlbedoImage(const Terrain& terrain);

/// OpenEXR, one FLOAT channel named `channel`, no compression loss (ZIP); the georeference in
/// the header when the image has one.
void WriteExr(const FloatImage& image, const std::string& path, const std::string& channel = "Y");
/// Reads the named FLOAT channel and the georeference back (for tests and tools); throws naming the path.
FloatImage ReadExr(const std::string& path, const std::string& channel = "Y");

/// terrain.yaml: the layout of height.exr and albedo.exr (size, spacing, the world position of
/// pixel (0, 0), axes, units) and the terrain's preset, seed and size, for tools that read the
/// grids without regolith.
void WriteTerrainYaml(const Terrain& terrain, const std::string& path);

/// "x,y,z,diameter" header, one rock a line: base centre on the ground [m], diameter [m].
void WriteRocksCsv(const std::vector<RockInstance>& rocks, const std::string& path);

}  // namespace regolith::terrain
