#include "terrain/far_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "terrain/noise.h"
#include "terrain/random.h"

namespace regolith::terrain {
namespace {

constexpr int kHillOctaves = 6;  // octaves the hill amplitude is normalised over [-]

/// One square loop: m segments per side, vertex j at perimeter parameter j / (4m), counter-
/// clockwise from the corner (cx - e, cy - e).
struct Loop {
  int first = 0;  ///< index of its vertex 0 in the mesh
  int m = 0;      ///< segments per side
  int size() const { return 4 * m; }
};

Eigen::Vector2d LoopPoint(double cx, double cy, double e, int m, int j) {
  const int side = j / m;
  const double s = -e + 2.0 * e * (j % m) / m;  // along the side, from its first corner
  switch (side) {
    case 0: return {cx + s, cy - e};
    case 1: return {cx + e, cy + s};
    case 2: return {cx - s, cy + e};
    default: return {cx - e, cy - s};
  }
}

/// The tile's border, vertex for vertex, at the exact positions RayScene gives the grid.
Loop AddTileLoop(const Heightfield& h, Mesh* mesh) {
  Loop loop{static_cast<int>(mesh->vertices.size()), h.nx - 1};
  const int n = h.nx - 1;
  for (int j = 0; j < loop.size(); ++j) {
    const int i = j % n;
    int ix = 0, iy = 0;
    switch (j / n) {
      case 0: ix = i; iy = 0; break;
      case 1: ix = n; iy = i; break;
      case 2: ix = n - i; iy = n; break;
      default: ix = 0; iy = n - i; break;
    }
    mesh->vertices.emplace_back(static_cast<float>(h.origin_x_m + ix * h.resolution_m),
                                static_cast<float>(h.origin_y_m + iy * h.resolution_m), h.At(ix, iy));
  }
  return loop;
}

/// Octaves of an fBm of coarsest wavelength `wavelength` whose finest is at least four cells.
int ResolvedOctaves(double wavelength, double cell_m, int max_octaves) {
  const int n = static_cast<int>(std::floor(std::log2(wavelength / (4.0 * cell_m)))) + 1;
  return std::clamp(n, 0, max_octaves);
}

struct RingHeight {
  FbmRelief relief, hills;
  double fade_m = 1.0, inv_two_r = 0.0;
  double At(double x, double y, double d_m, double cell_m) const {
    const auto fbm = [&](const FbmRelief& f, int max_octaves) {
      const int octaves = ResolvedOctaves(f.wavelength_m, cell_m, max_octaves);
      if (octaves == 0) return 0.0;
      return static_cast<double>(f.scale_m) *
             noise::Fbm2(static_cast<float>(x), static_cast<float>(y), f.wavelength_m, octaves, f.gain, f.seed);
    };
    const double u = std::min(d_m / fade_m, 1.0), w = u * u * (3.0 - 2.0 * u);  // smoothstep
    return fbm(relief, relief.grid_octaves) + w * fbm(hills, kHillOctaves) - (x * x + y * y) * inv_two_r;
  }
};

RingHeight MakeRingHeight(const FbmRelief& relief, const FarFieldConfig& c, uint64_t seed) {
  RingHeight h;
  h.relief = relief;
  h.hills.wavelength_m = static_cast<float>(c.hill_wavelength_m);
  h.hills.gain = relief.gain;
  double variance = 0.0;
  for (int i = 0; i < kHillOctaves; ++i) variance += std::pow(relief.gain, 2.0 * i);
  h.hills.scale_m = static_cast<float>(c.hill_relief_m / (noise::Gradient2StdDev() * std::sqrt(variance)));
  h.hills.seed = static_cast<uint32_t>(Rng(seed, "terrain.far_field.hills").Next());
  h.fade_m = c.fade_m;
  h.inv_two_r = c.planet_radius_m > 0.0 ? 0.5 / c.planet_radius_m : 0.0;
  return h;
}

/// Triangles between an inner and an outer loop, both counter-clockwise and starting on the same
/// corner: advance along whichever loop has the nearer next vertex by perimeter parameter
/// (compared exactly, as integer cross products), so every triangle has the ring's up side.
void Zip(const Loop& a, const Loop& b, Mesh* mesh) {
  const int na = a.size(), nb = b.size();
  int i = 0, j = 0;
  while (i < na || j < nb) {
    const int ia = a.first + i % na, jb = b.first + j % nb;
    const bool advance_a = j == nb || (i < na && static_cast<int64_t>(i + 1) * b.m <= static_cast<int64_t>(j + 1) * a.m);
    if (advance_a) {
      mesh->triangles.emplace_back(ia, jb, a.first + (i + 1) % na);
      ++i;
    } else {
      mesh->triangles.emplace_back(ia, jb, b.first + (j + 1) % nb);
      ++j;
    }
  }
}

}  // namespace

Mesh MakeFarField(const Heightfield& tile, const FbmRelief& relief, const FarFieldConfig& config, uint64_t seed) {
  if (tile.nx != tile.ny || tile.nx < 2)
    throw std::invalid_argument("far_field: the tile must be a square grid, got " + std::to_string(tile.nx) + "x" +
                                std::to_string(tile.ny));
  const double e0 = 0.5 * tile.SizeX();
  const double cx = tile.origin_x_m + e0, cy = tile.origin_y_m + e0;
  Mesh mesh;
  if (!config.enabled || config.extent_m <= e0) return mesh;
  const RingHeight height = MakeRingHeight(relief, config, seed);
  const int m = std::max(4, static_cast<int>(std::lround(2.0 / (config.growth - 1.0))));  // square cells
  Loop inner = AddTileLoop(tile, &mesh);
  for (double e = e0 * config.growth;; e *= config.growth) {
    e = std::min(e, config.extent_m);
    const Loop outer{static_cast<int>(mesh.vertices.size()), m};
    const double cell_m = 2.0 * e / m;
    for (int j = 0; j < outer.size(); ++j) {
      const Eigen::Vector2d p = LoopPoint(cx, cy, e, m, j);
      mesh.vertices.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                 static_cast<float>(height.At(p.x(), p.y(), e - e0, cell_m)));
    }
    Zip(inner, outer, &mesh);
    inner = outer;
    if (e >= config.extent_m) break;
  }
  return mesh;
}

}  // namespace regolith::terrain
