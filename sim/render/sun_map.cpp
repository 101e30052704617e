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

/// Visible fraction of the sun (0-255) from each of the points, lifted by lift_m[i], n_samples
/// jittered rays each (the jitter keyed by key and the point's index).
std::vector<uint8_t> CastVisibility(const RayScene& scene, const std::vector<Eigen::Vector3f>& points,
                                    const std::vector<float>& lift_m, const Eigen::Vector3f& sun_dir,
                                    float angular_radius_rad, int n_samples, uint64_t key) {
  std::vector<uint8_t> vis(points.size());
  const int n = static_cast<int>(points.size());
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
          rays.ox[i] = points[k].x();
          rays.oy[i] = points[k].y();
          rays.oz[i] = points[k].z() + lift_m[k];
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
      max_u_(static_cast<float>(hf.nx - 1)), max_v_(static_cast<float>(hf.ny - 1)), sun_dir_(sun_dir),
      vis_(static_cast<size_t>(hf.nx) * hf.ny) {
  const int n_samples = angular_radius_rad > 0.0f ? std::max(samples, 1) : 1;
  const uint64_t key = StreamId("sun_map_jitter");
  tbb::parallel_for(tbb::blocked_range<int>(0, ny_), [&](const tbb::blocked_range<int>& rows) {
    ScopedFlushDenormals ftz;
    RayPacket16 rays;
    uint8_t occluded[kPacketSize];
    for (int iy = rows.begin(); iy < rows.end(); ++iy) {
      for (int x0 = 0; x0 < nx_; x0 += kPacketSize) {
        int lit[kPacketSize] = {0};
        for (int s = 0; s < n_samples; ++s) {
          for (int i = 0; i < kPacketSize; ++i) {
            const int ix = std::min(x0 + i, nx_ - 1);
            const uint64_t h = HashCombine(key, (static_cast<uint64_t>(iy) * nx_ + ix) * 64 + s);
            const Eigen::Vector3f d = JitterSunDirection(sun_dir, angular_radius_rad, UnitFloat(h), UnitFloat(h << 24));
            rays.ox[i] = static_cast<float>(hf.origin_x_m + ix * hf.resolution_m);
            rays.oy[i] = static_cast<float>(hf.origin_y_m + iy * hf.resolution_m);
            rays.oz[i] = hf.At(ix, iy) + 1e-3f;  // lifted 1 mm so the vertex' own cells do not count
            rays.dx[i] = d.x();
            rays.dy[i] = d.y();
            rays.dz[i] = d.z();
            rays.tnear[i] = 1e-3f;
            rays.tfar[i] = 1e30f;
            rays.valid[i] = x0 + i < nx_ ? -1 : 0;
          }
          scene.Occluded16(rays, occluded, true);
          for (int i = 0; i < kPacketSize; ++i) lit[i] += occluded[i] ? 0 : 1;
        }
        for (int i = 0; i < kPacketSize && x0 + i < nx_; ++i)
          vis_[static_cast<size_t>(iy) * nx_ + x0 + i] = static_cast<uint8_t>((255 * lit[i] + n_samples / 2) / n_samples);
      }
    }
  });
  rays_cast_ = static_cast<int64_t>(nx_) * ny_ * n_samples;
  if (!far_field || far_field->vertices.empty()) return;
  far_field_ = far_field;
  // Lifted off the surface in proportion to the ring's cell size, which grows with distance.
  const float cx = static_cast<float>(hf.origin_x_m + 0.5 * hf.SizeX()), cy = static_cast<float>(hf.origin_y_m + 0.5 * hf.SizeY());
  std::vector<float> lift(far_field->vertices.size());
  for (size_t i = 0; i < lift.size(); ++i) {
    const Eigen::Vector3f& p = far_field->vertices[i];
    lift[i] = 1e-3f * std::max(1.0f, std::hypot(p.x() - cx, p.y() - cy) / 10.0f);
  }
  far_vis_ = CastVisibility(scene, far_field->vertices, lift, sun_dir, angular_radius_rad, n_samples,
                            StreamId("sun_map_jitter_far_field"));
  rays_cast_ += static_cast<int64_t>(far_vis_.size()) * n_samples;
}

}  // namespace regolith::sim
