#pragma once
// Hand-made terrains with exactly known geometry for the renderer tests (no terrain::Generate).
#include <Eigen/Geometry>

#include <cmath>
#include <functional>

#include "sim/render/renderer.h"
#include "terrain/terrain.h"

namespace regolith::sim::testing {

/// A terrain whose heightfield samples z = f(x, y) on a square grid centred on the origin; the
/// albedo field is constant (all contrasts 0), no rocks, no sky light unless asked.
inline terrain::Terrain MakeTerrain(double size_m, double res_m, const std::function<double(double, double)>& f,
                                    double albedo = 0.2, double sky_ambient = 0.0) {
  terrain::Terrain t;
  t.config.size_m = size_m;
  t.config.resolution_m = res_m;
  t.config.sky_ambient = sky_ambient;
  t.height.resolution_m = res_m;
  t.height.nx = t.height.ny = static_cast<int>(std::lround(size_m / res_m)) + 1;
  t.height.origin_x_m = t.height.origin_y_m = -0.5 * size_m;
  t.height.z.resize(static_cast<size_t>(t.height.nx) * t.height.ny);
  for (int iy = 0; iy < t.height.ny; ++iy)
    for (int ix = 0; ix < t.height.nx; ++ix)
      t.height.At(ix, iy) = static_cast<float>(f(t.height.origin_x_m + ix * res_m, t.height.origin_y_m + iy * res_m));
  terrain::AlbedoConfig ac;
  ac.mean = albedo;
  ac.large_contrast = ac.speckle_contrast = ac.pebble_contrast = ac.rock_contrast = 0.0;
  t.config.albedo = ac;
  t.albedo = terrain::AlbedoField(ac, 1);
  return t;
}

/// Unit cube [-0.5, 0.5]² x [0, 1] (base centred on the origin), outward counter-clockwise faces.
inline terrain::Mesh UnitCube() {
  terrain::Mesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back((i & 1) ? 0.5f : -0.5f, (i & 2) ? 0.5f : -0.5f, (i & 4) ? 1.0f : 0.0f);
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

/// Places a cube rock of side `side` with its base centre at (x, y, z).
inline void AddCubeRock(terrain::Terrain* t, double x, double y, double z, double side, float albedo) {
  if (t->rock_prototypes.empty()) t->rock_prototypes.push_back(UnitCube());
  terrain::RockInstance r;
  r.prototype = 0;
  r.T_world_rock = Eigen::Translation3f(Eigen::Vector3f(x, y, z)) * Eigen::Scaling(static_cast<float>(side));
  r.center_world = Eigen::Vector3d(x, y, z);
  r.diameter_m = side;
  r.albedo = albedo;
  t->rocks.push_back(r);
}

/// A camera at `position` looking straight down (image x = east, image y = south).
inline Eigen::Isometry3d LookDown(const Eigen::Vector3d& position) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = Eigen::Vector3d::UnitX();
  T.linear().col(1) = -Eigen::Vector3d::UnitY();
  T.linear().col(2) = -Eigen::Vector3d::UnitZ();
  T.translation() = position;
  return T;
}

/// A noiseless linear sensor (gamma 1, fixed exposure) for radiometric checks on 8-bit images.
inline RenderConfig LinearConfig(Brdf brdf = Brdf::kLambert) {
  RenderConfig c;
  c.brdf = brdf;
  c.sensor.noise = false;
  c.sensor.gamma = 1.0;
  return c;
}

inline StereoRigConfig SmallRig() {
  StereoRigConfig rig;
  rig.width = 160;
  rig.height = 120;
  rig.fx = 140.0;
  return rig;
}

inline Lighting Sun(double azimuth_deg, double elevation_deg, double sky = -1.0) {
  Lighting l;
  l.sun_azimuth_rad = azimuth_deg * M_PI / 180.0;
  l.sun_elevation_rad = elevation_deg * M_PI / 180.0;
  l.sky_ambient = sky;
  return l;
}

}  // namespace regolith::sim::testing
