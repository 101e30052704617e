#pragma once
// Sun visibility precomputed on the heightfield vertices, once per sun direction. The scene is
// static and the sun moves only between passes, so ground pixels look up their shadow (bilinear)
// instead of casting a shadow ray per pixel per frame. The far-field ring gets the same, on its
// vertices, interpolated over its triangles. Rocks and walls still cast exact rays.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "sim/render/ray_scene.h"
#include "terrain/heightfield.h"
#include "terrain/mesh.h"

namespace regolith::sim {

/// A unit direction inside the sun disc (uniform over the disc) for the two uniforms u1, u2.
Eigen::Vector3f JitterSunDirection(const Eigen::Vector3f& sun_dir, float angular_radius, float u1, float u2);

class SunVisibilityMap {
 public:
  /// Casts one occlusion ray per vertex (samples > 1 jittered rays over the disc of the given
  /// angular radius for soft shadows). The grid is the heightfield's.
  /// far_field (may be null or empty; must outlive the map): its vertices get a value too.
  SunVisibilityMap(const RayScene& scene, const terrain::Heightfield& height, const Eigen::Vector3f& sun_dir,
                   float angular_radius_rad, int samples, const terrain::Mesh* far_field = nullptr);
  /// Fraction of the sun visible at world (x, y) on the ground, bilinear between vertices.
  float At(float x, float y) const {
    const float u = std::min(std::max((x - origin_x_) * inv_res_, 0.0f), max_u_);
    const float v = std::min(std::max((y - origin_y_) * inv_res_, 0.0f), max_v_);
    const int ix = std::min(static_cast<int>(u), nx_ - 2), iy = std::min(static_cast<int>(v), ny_ - 2);
    const float fx = u - ix, fy = v - iy;
    const uint8_t* p = vis_.data() + static_cast<size_t>(iy) * nx_ + ix;
    const float top = p[0] + fx * (p[1] - p[0]);
    const float bottom = p[nx_] + fx * (p[nx_ + 1] - p[nx_]);
    return (top + fy * (bottom - top)) * (1.0f / 255.0f);
  }
  /// Fraction of the sun visible on far-field triangle `prim` at Embree barycentrics (u, v).
  float AtFarField(int prim, float u, float v) const {
    const Eigen::Vector3i& f = far_field_->triangles[prim];
    return ((1.0f - u - v) * far_vis_[f[0]] + u * far_vis_[f[1]] + v * far_vis_[f[2]]) * (1.0f / 255.0f);
  }
  const Eigen::Vector3f& sun_dir() const { return sun_dir_; }
  int64_t rays_cast() const { return rays_cast_; }

 private:
  int nx_, ny_;
  float origin_x_, origin_y_, inv_res_, max_u_, max_v_;
  Eigen::Vector3f sun_dir_;
  std::vector<uint8_t> vis_;
  const terrain::Mesh* far_field_ = nullptr;
  std::vector<uint8_t> far_vis_;  ///< per far-field vertex
  int64_t rays_cast_ = 0;
};

}  // namespace regolith::sim
