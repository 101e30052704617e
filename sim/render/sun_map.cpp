#include "sim/render/sun_map.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "sim/render/hash_random.h"

namespace regolith::sim {

Eigen::Vector3f JitterSunDirection(const Eigen::Vector3f& sun_dir, float angular_radius, float u1, float u2) {
  if (angular_radius <= 0.0f) return sun_dir;
  const Eigen::Vector3f helper = std::abs(sun_dir.z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX();
  const Eigen::Vector3f t1 = sun_dir.cross(helper).normalized(), t2 = sun_dir.cross(t1);
  const float r = std::tan(angular_radius) * std::sqrt(u1), phi = 6.2831853f * u2;
  return (sun_dir + r * (std::cos(phi) * t1 + std::sin(phi) * t2)).normalized();
}

namespace {

/// Visible fraction of the sun (0-255) from n points, the k-th at origin(k) (already lifted off its
/// surface), n_samples jittered rays each (the jitter keyed by key and k).
template <class Origin>
std::vector<uint8_t> CastVisibility(const RayScene& scene, int n, const Origin& origin, const Eigen::Vector3f& sun_dir,
                                    float angular_radius_rad, int n_samples, uint64_t key) {
  std::vector<uint8_t> vis(static_cast<size_t>(n));
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& range) {
    ScopedFlushDenormals ftz;
    RayPacket16 rays;
    uint8_t occluded[kPacketSize];
    for (int x0 = range.begin(); x0 < range.end(); x0 += kPacketSize) {
      int lit[kPacketSize] = {0};
      for (int s = 0; s < n_samples; ++s) {
        for (int i = 0; i < kPacketSize; ++i) {
          const int k = std::min(x0 + i, range.end() - 1);
          const uint64_t h = HashCombine(key, static_cast<uint64_t>(k) * 64 + s);
          const Eigen::Vector3f d = JitterSunDirection(sun_dir, angular_radius_rad, UnitFloat(h), UnitFloat(h << 24));
          const Eigen::Vector3f o = origin(k);
          rays.ox[i] = o.x();
          rays.oy[i] = o.y();
          rays.oz[i] = o.z();
          rays.dx[i] = d.x();
          rays.dy[i] = d.y();
          rays.dz[i] = d.z();
          rays.tnear[i] = 1e-3f;
          rays.tfar[i] = 1e30f;
          rays.valid[i] = x0 + i < range.end() ? -1 : 0;
        }
        scene.Occluded16(rays, occluded, true);
        for (int i = 0; i < kPacketSize; ++i) lit[i] += occluded[i] ? 0 : 1;
      }
      for (int i = 0; i < kPacketSize && x0 + i < range.end(); ++i)
        vis[x0 + i] = static_cast<uint8_t>((255 * lit[i] + n_samples / 2) / n_samples);
    }
  });
  return vis;
}

}  // namespace

SunVisibilityMap::SunVisibilityMap(const RayScene& scene, const terrain::Heightfield& hf,
                                   const Eigen::Vector3f& sun_dir, float angular_radius_rad, int samples,
                                   const terrain::Mesh* far_field)
    : nx_(hf.nx), ny_(hf.ny), origin_x_(static_cast<float>(hf.origin_x_m)),
      origin_y_(static_cast<float>(hf.origin_y_m)), inv_res_(static_cast<float>(1.0 / hf.resolution_m)),
      max_u_(static_cast<float>(hf.nx - 1)), max_v_(static_cast<float>(hf.ny - 1)), sun_dir_(sun_dir) {
  const int n_samples = angular_radius_rad > 0.0f ? std::max(samples, 1) : 1;
  const auto grid_point = [&hf](int k) {  // lifted 1 mm so the vertex' own cells do not count
    const int ix = k % hf.nx, iy = k / hf.nx;
    return Eigen::Vector3f(static_cast<float>(hf.origin_x_m + ix * hf.resolution_m),
                           static_cast<float>(hf.origin_y_m + iy * hf.resolution_m), hf.At(ix, iy) + 1e-3f);
  };
  vis_ = CastVisibility(scene, nx_ * ny_, grid_point, sun_dir, angular_radius_rad, n_samples, StreamId("sun_map_jitter"));
  rays_cast_ = static_cast<int64_t>(nx_) * ny_ * n_samples;
  if (!far_field || far_field->vertices.empty()) return;
  far_field_ = far_field;
  // Lifted off the surface in proportion to the ring's cell size, which grows with distance.
  const float cx = static_cast<float>(hf.origin_x_m + 0.5 * hf.SizeX()), cy = static_cast<float>(hf.origin_y_m + 0.5 * hf.SizeY());
  const auto ring_point = [&](int k) {
    const Eigen::Vector3f& p = far_field->vertices[k];
    const float lift_m = 1e-3f * std::max(1.0f, std::hypot(p.x() - cx, p.y() - cy) / 10.0f);
    return Eigen::Vector3f(p.x(), p.y(), p.z() + lift_m);
  };
  far_vis_ = CastVisibility(scene, static_cast<int>(far_field->vertices.size()), ring_point, sun_dir,
                            angular_radius_rad, n_samples, StreamId("sun_map_jitter_far_field"));
  rays_cast_ += static_cast<int64_t>(far_vis_.size()) * n_samples;
}

}  // namespace regolith::sim
