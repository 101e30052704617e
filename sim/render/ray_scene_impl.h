#pragma once
// Private to RayScene's .cpp files: the Embree handles behind RayScene. Never include elsewhere.
#include <embree3/rtcore.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/render/ray_scene.h"

namespace regolith::sim {

/// Embree reports errors through a callback; registered once per device in RayScene's constructor.
struct RaySceneErrorSink {
  std::mutex mutex;
  std::string first;
};

struct RayScene::Impl {
  RaySceneErrorSink errors;
  RTCDevice device = nullptr;
  RTCScene root = nullptr;
  std::vector<RTCScene> prototypes;
  RTCScene rover = nullptr;  // the rover body in its own frame (shadow tests only), or none
  std::vector<uint8_t> semantic_of_geom;  // root geomID -> terrain::SurfaceId
  std::vector<int32_t> rock_of_geom;      // root geomID -> rock index or -1
  std::vector<Eigen::Matrix3f> rock_normal_matrix;  // object -> world normals (inverse transpose)
  std::vector<int32_t> rock_prototype;              // rock index -> prototype index
  // Per prototype, per triangle corner (3·primID + k): the smooth object-space vertex normal.
  std::vector<std::vector<Eigen::Vector3f>> corner_normals;
  // The far-field ring (world space, no instance): its geomID and per-corner smooth normals.
  unsigned far_field_geom = RTC_INVALID_GEOMETRY_ID;
  std::vector<Eigen::Vector3f> far_field_corners;
  // Heightfield slope (dz/dx, dz/dy) per vertex from central differences, interleaved, and the
  // grid it lives on; the ground's shading normal interpolates it bilinearly.
  std::vector<float> ground_slope;
  int grid_nx = 0, grid_ny = 0;
  float grid_origin_x = 0.0f, grid_origin_y = 0.0f, grid_inv_res = 1.0f;
  int64_t ground_triangles = 0;

  ~Impl() {
    if (root) rtcReleaseScene(root);
    if (rover) rtcReleaseScene(rover);
    for (RTCScene s : prototypes) rtcReleaseScene(s);
    if (device) rtcReleaseDevice(device);
  }
  void SetGeom(unsigned id, terrain::SurfaceId semantic, int32_t rock) {
    if (semantic_of_geom.size() <= id) {
      semantic_of_geom.resize(id + 1, 0);
      rock_of_geom.resize(id + 1, -1);
    }
    semantic_of_geom[id] = static_cast<uint8_t>(semantic);
    rock_of_geom[id] = rock;
  }
  void ThrowOnError(const char* stage) {
    std::lock_guard<std::mutex> lock(errors.mutex);
    if (!errors.first.empty()) throw std::runtime_error(std::string("RayScene ") + stage + ": " + errors.first);
  }
  void AttachRocks(const terrain::Terrain& terrain);
  void BuildGroundSlopes(const terrain::Heightfield& hf);
  void BuildRockNormals(const terrain::Terrain& terrain);
  /// The ring's corner normals; its first `border` vertices are the tile's border loop.
  void AttachFarField(const terrain::Mesh& ring, size_t border);
  /// Smooth shading normal of the ground at world (x, y) (bilinear in the vertex slopes).
  Eigen::Vector3f GroundNormal(float x, float y) const;
  /// Smooth world-space normal (not unit) of a rock's triangle at barycentrics (u, v).
  Eigen::Vector3f RockNormal(int32_t rock, unsigned prim, float u, float v) const;
  /// Smooth world-space normal (not unit) of a far-field triangle at barycentrics (u, v).
  Eigen::Vector3f FarFieldNormal(unsigned prim, float u, float v) const;
};

}  // namespace regolith::sim
