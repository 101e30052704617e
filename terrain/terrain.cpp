#include "terrain/terrain.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "terrain/craters.h"
#include "terrain/noise.h"
#include "terrain/random.h"
#include "terrain/rocks.h"

namespace regolith::terrain {
namespace {

// Writes "field: value must ..." for the first violated condition (checked in declaration order).
class Checker {
 public:
  template <typename T>
  Checker& Require(bool ok, const char* field, T value, const char* must) {
    if (!ok && message_.empty()) {
      std::ostringstream out;
      out << field << ": " << value << " must " << must;
      message_ = out.str();
    }
    return *this;
  }
  const std::string& message() const { return message_; }

 private:
  std::string message_;
};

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

bool TerrainConfig::IsValid(std::string* why) const {
  Checker c;
  c.Require(size_m > 0.0, "terrain.size_m", size_m, "be > 0")
      .Require(resolution_m > 0.0, "terrain.resolution_m", resolution_m, "be > 0")
      .Require(!(size_m > 0.0 && resolution_m > 0.0) || size_m / resolution_m <= 20000.0,
               "terrain.resolution_m", resolution_m, "give at most 20000 cells per side")
      .Require(!(size_m > 0.0 && resolution_m > 0.0) || size_m / resolution_m >= 2.0,
               "terrain.resolution_m", resolution_m, "give at least 2 cells per side")
      .Require(relief_m >= 0.0, "terrain.relief_m", relief_m, "be >= 0")
      .Require(relief_wavelength_m > 0.0, "terrain.relief_wavelength_m", relief_wavelength_m, "be > 0")
      .Require(roughness > 0.0 && roughness < 1.0, "terrain.roughness", roughness, "be in (0, 1)")
      .Require(sky_ambient >= 0.0, "terrain.sky_ambient", sky_ambient, "be >= 0")
      .Require(wall_height_m >= 0.0, "terrain.wall_height_m", wall_height_m, "be >= 0")
      .Require(craters.sfd_c > 0.0, "terrain.craters.sfd_c", craters.sfd_c, "be > 0")
      .Require(craters.sfd_b > 0.0, "terrain.craters.sfd_b", craters.sfd_b, "be > 0")
      .Require(craters.min_diameter_m > 0.0, "terrain.craters.min_diameter_m", craters.min_diameter_m, "be > 0")
      .Require(craters.max_diameter_m > craters.min_diameter_m, "terrain.craters.max_diameter_m",
               craters.max_diameter_m, "be > craters.min_diameter_m")
      .Require(craters.depth_ratio > 0.0 && craters.depth_ratio < 0.5, "terrain.craters.depth_ratio",
               craters.depth_ratio, "be in (0, 0.5)")
      .Require(craters.rim_ratio >= 0.0 && craters.rim_ratio < craters.depth_ratio, "terrain.craters.rim_ratio",
               craters.rim_ratio, "be in [0, depth_ratio)")
      .Require(craters.freshness_min > 0.0 && craters.freshness_min <= 1.0, "terrain.craters.freshness_min",
               craters.freshness_min, "be in (0, 1]")
      .Require(rocks.k > 0.0 && rocks.k < 1.0, "terrain.rocks.k", rocks.k, "be in (0, 1)")
      .Require(rocks.min_diameter_m > 0.0, "terrain.rocks.min_diameter_m", rocks.min_diameter_m, "be > 0")
      .Require(rocks.max_diameter_m > rocks.min_diameter_m, "terrain.rocks.max_diameter_m",
               rocks.max_diameter_m, "be > rocks.min_diameter_m")
      .Require(rocks.prototypes >= 1, "terrain.rocks.prototypes", rocks.prototypes, "be >= 1")
      .Require(rocks.burial >= 0.0 && rocks.burial < 1.0, "terrain.rocks.burial", rocks.burial, "be in [0, 1)")
      .Require(rocks.flattening > 0.0, "terrain.rocks.flattening", rocks.flattening, "be > 0")
      .Require(rocks.albedo_mean > 0.0f && rocks.albedo_mean <= 1.0f, "terrain.rocks.albedo_mean",
               rocks.albedo_mean, "be in (0, 1]")
      .Require(rocks.albedo_spread >= 0.0f, "terrain.rocks.albedo_spread", rocks.albedo_spread, "be >= 0")
      .Require(rocks.subdivisions >= 0 && rocks.subdivisions <= 4, "terrain.rocks.subdivisions",
               rocks.subdivisions, "be in [0, 4]")
      .Require(rocks.max_tilt_rad >= 0.0, "terrain.rocks.max_tilt_rad", rocks.max_tilt_rad, "be >= 0");
  std::string albedo_why;
  if (c.message().empty() && !albedo.IsValid(&albedo_why)) {
    if (why) *why = "terrain." + albedo_why;
    return false;
  }
  if (why) *why = c.message();
  return c.message().empty();
}

Terrain Generate(const TerrainConfig& config) {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument(why);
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
