#pragma once
// Writers of a generated terrain: PLY mesh (terrain + rocks + walls, world frame), single-channel
// float EXR images of height and albedo, and the rock list as CSV. Every failure to write throws
// std::runtime_error naming the path.
#include <string>
#include <vector>

#include "terrain/mesh.h"
#include "terrain/terrain.h"

namespace regolith::terrain {

/// A single-channel float image; row 0 is the top (north, largest y) as images are viewed.
struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  ///< row-major, pixels[row * width + col]
};

/// Terrain mesh, every rock instance transformed to the world, and the walls, as one mesh.
Mesh WorldMesh(const Terrain& terrain);

/// Binary little-endian PLY ("vertex" x,y,z float; "face" uchar-counted int indices).
void WritePly(const Mesh& mesh, const std::string& path);

/// Heights [m] on the grid, north up (image row 0 = grid row ny-1).
FloatImage HeightImage(const Heightfield& height);
/// Ground albedo sampled at each grid point (x, y, z) of the heightfield, north up.
FloatImage AlbedoImage(const Terrain& terrain);

/// OpenEXR, one FLOAT channel named `channel`, no compression loss (ZIP).
void WriteExr(const FloatImage& image, const std::string& path, const std::string& channel = "Y");
/// Reads the named FLOAT channel back (for tests and tools); throws naming the path.
FloatImage ReadExr(const std::string& path, const std::string& channel = "Y");

/// "x,y,z,diameter" header, one rock a line: base centre on the ground [m], diameter [m].
void WriteRocksCsv(const std::vector<RockInstance>& rocks, const std::string& path);

}  // namespace regolith::terrain
