// The benchmark baseline: the same primary + shadow rays as the renderer, through bare Embree
// calls and nothing else (no shading, no sensor), so `regolith bench render` can print a ratio.
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <atomic>

#include "sim/render/packet_layout.h"
#include "sim/render/ray_scene.h"
#include "sim/render/ray_scene_impl.h"

namespace regolith::sim {

int64_t RayScene::CastBare(const Eigen::Isometry3d& T_world_cam, const PinholeCamera& camera,
                           const Eigen::Vector3f& sun_dir) const {
  const Eigen::Matrix3f R = T_world_cam.linear().cast<float>();
  const Eigen::Vector3f o = T_world_cam.translation().cast<float>();
  const int tiles_x = (camera.width + 7) / 8, tiles_y = (camera.height + 7) / 8;
  std::atomic<int64_t> lit{0};
  RTCScene root = impl_->root;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 0, tiles_x), [&](const tbb::blocked_range2d<int>& r) {
    ScopedFlushDenormals ftz;
    int64_t local_lit = 0;
    RTCIntersectContext primary_ctx, shadow_ctx;
    rtcInitIntersectContext(&primary_ctx);
    rtcInitIntersectContext(&shadow_ctx);
    primary_ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // the same hints as RayScene uses
    shadow_ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty) {
      for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx) {
        for (int part = 0; part < packet_layout::kPacketsPerTile; ++part) {  // the renderer's packets
          alignas(64) int valid[16];
          alignas(64) RTCRayHit16 rh;
          for (int i = 0; i < 16; ++i) {
            int u, v;
            packet_layout::Pixel(tx, ty, part, i, &u, &v);
            valid[i] = (u < camera.width && v < camera.height) ? -1 : 0;
            const Eigen::Vector3f d = R * Eigen::Vector3f(static_cast<float>((u - camera.cx) / camera.fx),
                                                          static_cast<float>((v - camera.cy) / camera.fy), 1.0f);
            rh.ray.org_x[i] = o.x(); rh.ray.org_y[i] = o.y(); rh.ray.org_z[i] = o.z();
            rh.ray.dir_x[i] = d.x(); rh.ray.dir_y[i] = d.y(); rh.ray.dir_z[i] = d.z();
            rh.ray.tnear[i] = 0.0f;
            rh.ray.tfar[i] = 1e30f;
            rh.ray.time[i] = 0.0f;
            rh.ray.mask[i] = 0xFFFFFFFFu;
            rh.ray.id[i] = static_cast<unsigned>(i);
            rh.ray.flags[i] = 0;
            rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
          }
          rtcIntersect16(valid, root, &primary_ctx, &rh);
          alignas(64) RTCRay16 shadow;
          alignas(64) int shadow_valid[16];
          for (int i = 0; i < 16; ++i) {
            const bool hit = valid[i] != 0 && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
            shadow_valid[i] = hit ? -1 : 0;
            const float t = hit ? rh.ray.tfar[i] : 0.0f;  // a miss keeps a finite origin (see ToEmbree)
            shadow.org_x[i] = rh.ray.org_x[i] + t * rh.ray.dir_x[i];
            shadow.org_y[i] = rh.ray.org_y[i] + t * rh.ray.dir_y[i];
            shadow.org_z[i] = rh.ray.org_z[i] + t * rh.ray.dir_z[i];
            shadow.dir_x[i] = sun_dir.x(); shadow.dir_y[i] = sun_dir.y(); shadow.dir_z[i] = sun_dir.z();
            shadow.tnear[i] = 1e-3f;
            shadow.tfar[i] = 1e30f;
            shadow.time[i] = 0.0f;
            shadow.mask[i] = 0xFFFFFFFFu;
            shadow.id[i] = static_cast<unsigned>(i);
            shadow.flags[i] = 0;
          }
          rtcOccluded16(shadow_valid, root, &shadow_ctx, &shadow);
          for (int i = 0; i < 16; ++i) local_lit += (shadow_valid[i] != 0 && shadow.tfar[i] >= 0.0f) ? 1 : 0;
        }
      }
    }
    lit += local_lit;
  });
  return lit.load();
}

}  // namespace regolith::sim
