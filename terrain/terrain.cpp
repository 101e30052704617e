#include "terrain/terrain.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "terrain/craters.h"
#include "terrain/far_field_rocks.h"
#include "terrain/noise.h"
#include "terrain/random.h"
#include "terrain/rocks.h"

namespace regolith::terrain {
namespace {


// The octaves down to three grid cells (MakeFbmRelief); the finer ones are the micro-relief.
void FillFbm(const FbmRelief& f, Heightfield* h) {
  tbb::parallel_for(0, h->ny, [&](int iy) {
    const float y = static_cast<float>(h->origin_y_m + iy * h->resolution_m);
    for (int ix = 0; ix < h->nx; ++ix) {
      const float x = static_cast<float>(h->origin_x_m + ix * h->resolution_m);
      h->At(ix, iy) = f.scale_m * noise::Fbm2(x, y, f.wavelength_m, f.grid_octaves, f.gain, f.seed);
    }
  });
}

// Four inward-facing wall quads on the border of the area, from below the lowest ground to the top.
Mesh MakeWalls(const Heightfield& h, double top) {
  Mesh walls;
  float lowest = 0.0f;
  for (float z : h.z) lowest = std::min(lowest, z);
  const float x0 = static_cast<float>(h.origin_x_m), y0 = static_cast<float>(h.origin_y_m);
  const float x1 = static_cast<float>(h.origin_x_m + h.SizeX()), y1 = static_cast<float>(h.origin_y_m + h.SizeY());
  const float zb = lowest - 0.1f, zt = static_cast<float>(top);
  const Eigen::Vector2f corners[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};  // counter-clockwise
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2f a = corners[i], b = corners[(i + 1) % 4];
    const int base = static_cast<int>(walls.vertices.size());
    walls.vertices.insert(walls.vertices.end(), {{a.x(), a.y(), zb}, {b.x(), b.y(), zb}, {b.x(), b.y(), zt}, {a.x(), a.y(), zt}});
    // Inside the area lies to the left of a→b: (b_t - a_b) × (b_b - a_b) ∝ up × (b - a) points inward.
    walls.triangles.push_back({base, base + 2, base + 1});
    walls.triangles.push_back({base, base + 3, base + 2});
  }
  return walls;
}

}  // namespace

bool CraterConfig::IsValid(std::string* why) const {
  if (!config::Validate(*this, why)) return false;
  std::ostringstream out;
  if (!(max_diameter_m > min_diameter_m)) {
    out << "max_diameter_m: " << max_diameter_m << " must be > min_diameter_m (" << min_diameter_m << ")";
  } else if (!(rim_ratio < depth_ratio)) {
    out << "rim_ratio: " << rim_ratio << " must be < depth_ratio (" << depth_ratio << ")";
  }
  if (why) *why = out.str();
  return out.str().empty();
}

bool RockConfig::IsValid(std::string* why) const {
  if (!config::Validate(*this, why)) return false;
  std::ostringstream out;
  if (!(max_diameter_m > min_diameter_m)) {
    out << "max_diameter_m: " << max_diameter_m << " must be > min_diameter_m (" << min_diameter_m << ")";
  }
  if (why) *why = out.str();
  return out.str().empty();
}

const config::EnumNames<Preset>& TerrainConfig::PresetNames() {
  static const config::EnumNames<Preset> names = {
      {"lab", Preset::kLab}, {"etna", Preset::kEtna}, {"lunar", Preset::kLunar}, {"mars", Preset::kMars}};
  return names;
}

bool TerrainConfig::IsValid(std::string* why) const {
  if (why) why->clear();
  if (!config::Validate(*this, why)) return false;
  const double cells = size_m / resolution_m;
  std::ostringstream out;
  if (cells > 20000.0) out << "resolution_m: " << resolution_m << " gives more than 20000 cells per side";
  if (cells < 2.0) out << "resolution_m: " << resolution_m << " gives fewer than 2 cells per side";
  if (out.str().empty() && far_field.enabled && !(far_field.extent_m > 0.5 * size_m))
    out << "far_field.extent_m: " << far_field.extent_m << " must be > half of size_m (" << 0.5 * size_m << ")";
  if (why) *why = out.str();
  return out.str().empty();
}

Terrain Generate(const TerrainConfig& config) {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument("terrain." + why);
  Terrain t;
  t.config = config;
  const int n = static_cast<int>(std::lround(config.size_m / config.resolution_m)) + 1;
  t.height.nx = t.height.ny = n;
  t.height.resolution_m = config.resolution_m;
  t.height.origin_x_m = t.height.origin_y_m = -0.5 * (n - 1) * config.resolution_m;
  t.height.z.assign(static_cast<size_t>(n) * n, 0.0f);
  const FbmRelief fbm = MakeFbmRelief(config);
  FillFbm(fbm, &t.height);
  t.micro_relief = MicroRelief(fbm);
  const double lo = t.height.origin_x_m, hi = lo + t.height.SizeX();
  t.craters = SampleCraters(config.craters, lo, lo, hi, hi, config.seed);
  ApplyCraters(t.craters, config.craters, &t.height);
  if (config.rocks.enabled) {
    t.rock_prototypes = MakeRockPrototypes(config.rocks, config.seed);
    t.rocks = PlaceRocks(config.rocks, t.height, t.rock_prototypes, config.seed);
  }
  if (config.wall_height_m > 0.0) t.walls = MakeWalls(t.height, config.wall_height_m);
  t.far_field = MakeFarField(t.height, fbm, config.far_field, config.seed);  // after the craters: it meets the final border
  ApplyCratersToFarField(t.craters, config.craters, t.height, config.far_field.growth, config.seed, &t.far_field);
  const std::vector<RockInstance> ring_rocks =  // after the ring's craters: they sit on its final surface
      PlaceFarFieldRocks(config.rocks, config.far_field, t.height, t.far_field, t.rock_prototypes, config.seed);
  t.rocks.insert(t.rocks.end(), ring_rocks.begin(), ring_rocks.end());
  t.albedo = AlbedoField(config.albedo, noise::Mix64(config.seed ^ StreamId("albedo")));
  return t;
}

Mesh HeightfieldMesh(const Heightfield& h) {
  Mesh mesh;
  mesh.vertices.resize(static_cast<size_t>(h.nx) * h.ny);
  mesh.triangles.resize(2 * static_cast<size_t>(h.nx - 1) * (h.ny - 1));
  tbb::parallel_for(0, h.ny, [&](int iy) {
    for (int ix = 0; ix < h.nx; ++ix)
      mesh.vertices[static_cast<size_t>(iy) * h.nx + ix] =
          Eigen::Vector3f(static_cast<float>(h.origin_x_m + ix * h.resolution_m),
                          static_cast<float>(h.origin_y_m + iy * h.resolution_m), h.At(ix, iy));
    if (iy == h.ny - 1) return;
    for (int ix = 0; ix + 1 < h.nx; ++ix) {
      const int a = iy * h.nx + ix, b = a + 1, c = a + h.nx, d = c + 1;
      const size_t t = 2 * (static_cast<size_t>(iy) * (h.nx - 1) + ix);
      mesh.triangles[t] = Eigen::Vector3i(a, b, d);      // counter-clockwise seen from above (+z)
      mesh.triangles[t + 1] = Eigen::Vector3i(a, d, c);
    }
  });
  return mesh;
}

}  // namespace regolith::terrain
