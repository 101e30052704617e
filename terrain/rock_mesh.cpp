// Irregular rock prototypes: noise-displaced, fractured, flattened icospheres.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "terrain/noise.h"
#include "terrain/random.h"
#include "terrain/rocks.h"

namespace regolith::terrain {
namespace {

Mesh Icosahedron() {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  Mesh m;
  m.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& v : m.vertices) v.normalize();
  return m;
}

// Loop-style midpoint subdivision on the unit sphere (each level: 4× triangles).
Mesh Subdivide(const Mesh& in) {
  Mesh out;
  out.vertices = in.vertices;
  std::map<std::pair<int, int>, int> midpoints;
  const auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto it = midpoints.find(key);
    if (it != midpoints.end()) return it->second;
    out.vertices.push_back((in.vertices[a] + in.vertices[b]).normalized());
    return midpoints[key] = static_cast<int>(out.vertices.size()) - 1;
  };
  for (const auto& t : in.triangles) {
    const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    out.triangles.insert(out.triangles.end(), {{t[0], ab, ca}, {t[1], bc, ab}, {t[2], ca, bc}, {ab, bc, ca}});
  }
  return out;
}

// Scales x/y to unit mean diameter and z to the wanted height, base centre at the origin.
void NormaliseToBase(Mesh* mesh, double height) {
  Eigen::Vector3f lo = mesh->vertices[0], hi = mesh->vertices[0];
  for (const auto& v : mesh->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3f extent = hi - lo;
  const float xy = 2.0f / (extent.x() + extent.y());
  const Eigen::Vector3f scale(xy, xy, static_cast<float>(height) / extent.z());
  const Eigen::Vector3f origin(0.5f * (lo.x() + hi.x()), 0.5f * (lo.y() + hi.y()), lo.z());
  for (auto& v : mesh->vertices) v = (v - origin).cwiseProduct(scale);
}

}  // namespace

Mesh MakeRockPrototype(const RockConfig& config, uint64_t seed, int index) {
  // The shape depends on (seed, index) only; the subdivision level just samples it more finely.
  Rng rng(seed, "rock.prototype", static_cast<uint64_t>(index));
  Mesh mesh = Icosahedron();
  for (int i = 0; i < config.subdivisions; ++i) mesh = Subdivide(mesh);
  // Random ellipsoid, then radial fBm (lumps), then fracture planes (the flat faces of broken rock).
  const Eigen::Vector3f axes(rng.Uniform(0.8, 1.2), rng.Uniform(0.8, 1.2), rng.Uniform(0.8, 1.2));
  const uint32_t noise_seed = static_cast<uint32_t>(rng.Next());
  std::vector<std::pair<Eigen::Vector3f, float>> planes;
  const int cuts = 3 + static_cast<int>(rng.Next() % 4);
  for (int i = 0; i < cuts; ++i) {
    Eigen::Vector3f n(rng.Normal(), rng.Normal(), rng.Normal());
    planes.emplace_back(n.normalized(), static_cast<float>(rng.Uniform(0.65, 0.9)));
  }
  for (auto& v : mesh.vertices) {
    float lump = 0.0f, amplitude = 0.18f, frequency = 1.6f;
    for (int o = 0; o < 4; ++o, amplitude *= 0.5f, frequency *= 2.1f)
      lump += amplitude * noise::Gradient3(v.x() * frequency, v.y() * frequency, v.z() * frequency,
                                           noise_seed + o);
    v = v.cwiseProduct(axes) * (1.0f + lump);
    for (const auto& [n, d] : planes) {
      const float excess = v.dot(n) - d;
      if (excess > 0.0f) v -= excess * n;
    }
  }
  NormaliseToBase(&mesh, config.flattening * rng.Uniform(0.8, 1.2));
  return mesh;
}

std::vector<Mesh> MakeRockPrototypes(const RockConfig& config, uint64_t seed) {
  std::vector<Mesh> prototypes;
  RockConfig fine = config;
  fine.subdivisions = config.subdivisions + 1;
  for (int i = 0; i < config.prototypes; ++i) prototypes.push_back(MakeRockPrototype(config, seed, i));
  for (int i = 0; i < config.prototypes; ++i) prototypes.push_back(MakeRockPrototype(fine, seed, i));
  return prototypes;
}

}  // namespace regolith::terrain
