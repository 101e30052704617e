#include "sim/render/render_view.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/render/hash_random.h"
#include "sim/render/packet_layout.h"

namespace regolith::sim {

namespace {

constexpr int kTile = packet_layout::kTileSide;  // tiles of 4 packets (packet_layout.h)
constexpr float kInvPi = 0.318309886f;

struct PacketPixels {
  int u[kPacketSize], v[kPacketSize];
  int32_t valid[kPacketSize];
};

PacketPixels PixelsOf(const PinholeCamera& cam, int tx, int ty, int part) {
  PacketPixels px;
  for (int i = 0; i < kPacketSize; ++i) {
    packet_layout::Pixel(tx, ty, part, i, &px.u[i], &px.v[i]);
    px.valid[i] = (px.u[i] < cam.width && px.v[i] < cam.height) ? -1 : 0;
  }
  return px;
}

/// Primary rays with camera-frame direction (x/z, y/z, 1): the hit parameter t is the z-depth.
void MakePrimary(const ViewShading& sh, const PinholeCamera& cam, const Eigen::Matrix3f& R, const Eigen::Vector3f& o,
                 int sample, const PacketPixels& px, RayPacket16* rays) {
  const Eigen::Vector2f off = sh.offsets[sample];
  const float ifx = static_cast<float>(1.0 / cam.fx), ify = static_cast<float>(1.0 / cam.fy);
  const float cx = static_cast<float>(cam.cx), cy = static_cast<float>(cam.cy);
  for (int i = 0; i < kPacketSize; ++i) {
    Eigen::Vector2f xy;
    if (sh.distorted && px.valid[i]) {
      xy = sh.distorted->xy_per_sample[sample][static_cast<size_t>(px.v[i]) * cam.width + px.u[i]];
    } else {
      xy = Eigen::Vector2f((px.u[i] + off.x() - cx) * ifx, (px.v[i] + off.y() - cy) * ify);
    }
    const Eigen::Vector3f d = R.col(0) * xy.x() + R.col(1) * xy.y() + R.col(2);
    rays->ox[i] = o.x();
    rays->oy[i] = o.y();
    rays->oz[i] = o.z();
    rays->dx[i] = d.x();
    rays->dy[i] = d.y();
    rays->dz[i] = d.z();
    rays->tnear[i] = 0.0f;
    rays->tfar[i] = std::numeric_limits<float>::infinity();
    rays->valid[i] = px.valid[i];
  }
}

float AlbedoAt(const terrain::Terrain& terrain, uint8_t semantic, int32_t rock, const Eigen::Vector3f& p) {
  switch (static_cast<terrain::SurfaceId>(semantic)) {
    case terrain::SurfaceId::kRock: return terrain.albedo.RockAt(p, terrain.rocks[rock].albedo);
    case terrain::SurfaceId::kWall: return terrain.wall_albedo;
    default: return terrain.albedo.At(p);
  }
}

/// Shades one packet of hits: BRDF · sun visibility + sky ambient. Ground visibility comes from
/// the sun map when there is one; everything else casts one (jittered) shadow ray.
void ShadePacket(const ViewShading& sh, const RayPacket16& rays, const HitPacket16& hits, const PacketPixels& px,
                 int sample, float radiance[kPacketSize]) {
  alignas(64) RayPacket16 shadow;
  float direct[kPacketSize];
  bool any_ray = false;
  const Eigen::Vector3f& l = sh.sun_dir;
  for (int i = 0; i < kPacketSize; ++i) {
    // Inactive lanes still hold finite data: garbage (NaN) lanes can stall Embree's traversal.
    shadow.ox[i] = shadow.oy[i] = shadow.oz[i] = 0.0f;
    shadow.dx[i] = l.x(); shadow.dy[i] = l.y(); shadow.dz[i] = l.z();
    shadow.tnear[i] = 0.0f;
    shadow.tfar[i] = -1.0f;
    shadow.valid[i] = 0;
    direct[i] = 0.0f;
    if (!px.valid[i]) continue;
    if (hits.semantic[i] == 0) {
      radiance[i] = sh.sky_ambient * kInvPi;  // uniform sky of irradiance sky_ambient · E_sun
      continue;
    }
    const Eigen::Vector3f d(rays.dx[i], rays.dy[i], rays.dz[i]);
    const Eigen::Vector3f p = Eigen::Vector3f(rays.ox[i], rays.oy[i], rays.oz[i]) + hits.t[i] * d;
    const Eigen::Vector3f n(hits.nx[i], hits.ny[i], hits.nz[i]);
    const Eigen::Vector3f v = -d.normalized();
    const float albedo = AlbedoAt(*sh.terrain, hits.semantic[i], hits.rock[i], p);
    const ShadeGeometry g{n.dot(l), n.dot(v), l.dot(v)};
    // Sky: a Lambertian term with the view factor (1 + n_z)/2 of a uniform sky hemisphere.
    radiance[i] = albedo * kInvPi * sh.sky_ambient * 0.5f * (1.0f + n.z());
    if (g.cos_i <= 0.0f) continue;  // attached shadow: no ray needed
    direct[i] = sh.reflectance->Eval(albedo, g);
    if (sh.sun_map && hits.semantic[i] == static_cast<uint8_t>(terrain::SurfaceId::kGround)) {
      radiance[i] += direct[i] * sh.sun_map->At(p.x(), p.y());
      continue;
    }
    Eigen::Vector3f ld = l;
    if (sh.sun_radius_rad > 0.0f) {
      const uint64_t h = HashCombine(sh.jitter_key, (static_cast<uint64_t>(px.v[i]) << 32 | px.u[i]) * 64 + sample);
      ld = JitterSunDirection(l, sh.sun_radius_rad, UnitFloat(h), UnitFloat(h << 24));
    }
    const Eigen::Vector3f o = p + 1e-3f * n;  // 1 mm off the surface against self-intersection
    shadow.ox[i] = o.x(); shadow.oy[i] = o.y(); shadow.oz[i] = o.z();
    shadow.dx[i] = ld.x(); shadow.dy[i] = ld.y(); shadow.dz[i] = ld.z();
    shadow.tnear[i] = 1e-4f;
    shadow.tfar[i] = std::numeric_limits<float>::infinity();
    shadow.valid[i] = -1;
    any_ray = true;
  }
  if (!any_ray) return;
  uint8_t occluded[kPacketSize];
  sh.scene->Occluded16(shadow, occluded, true);
  for (int i = 0; i < kPacketSize; ++i)
    if (shadow.valid[i] && !occluded[i]) radiance[i] += direct[i];
}

void WriteTruth(const RayPacket16& rays, const HitPacket16& hits, const PacketPixels& px, RadianceView* out) {
  for (int i = 0; i < kPacketSize; ++i) {
    if (!px.valid[i]) continue;
    const bool hit = hits.semantic[i] != 0;
    out->depth.at<float>(px.v[i], px.u[i]) = hit ? hits.t[i] : 0.0f;  // t = z-depth (ray z = 1)
    out->semantic.at<uint8_t>(px.v[i], px.u[i]) = hits.semantic[i];
  }
}

void TraceTile(const ViewShading& sh, const PinholeCamera& cam, const Eigen::Matrix3f& R, const Eigen::Vector3f& o,
               int tx, int ty, RadianceView* out) {
  const int n_total = static_cast<int>(sh.offsets.size());
  const bool centre_shaded = n_total == sh.shading_samples;  // odd n: sample 0 is the centre
  const float inv_n = 1.0f / static_cast<float>(sh.shading_samples);
  alignas(64) RayPacket16 rays;
  alignas(64) HitPacket16 hits;
  for (int part = 0; part < packet_layout::kPacketsPerTile; ++part) {
    const PacketPixels px = PixelsOf(cam, tx, ty, part);
    if (px.valid[0] == 0) continue;  // the whole packet lies below the image
    float acc[kPacketSize] = {0.0f};
    for (int s = 0; s < n_total; ++s) {
      MakePrimary(sh, cam, R, o, s, px, &rays);
      sh.scene->Intersect16(rays, &hits, true);
      if ((centre_shaded && s == 0) || s == sh.shading_samples) WriteTruth(rays, hits, px, out);
      if (s >= sh.shading_samples) continue;
      float radiance[kPacketSize];
      ShadePacket(sh, rays, hits, px, s, radiance);
      for (int i = 0; i < kPacketSize; ++i) acc[i] += radiance[i];
    }
    for (int i = 0; i < kPacketSize; ++i)
      if (px.valid[i]) out->radiance.at<float>(px.v[i], px.u[i]) = acc[i] * inv_n;
  }
}

}  // namespace

std::vector<Eigen::Vector2f> SubPixelOffsets(int n) {
  std::vector<Eigen::Vector2f> offsets;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) offsets.emplace_back((i + 0.5f) / n - 0.5f, (j + 0.5f) / n - 0.5f);
  if (n % 2 == 1) {
    std::swap(offsets[0], offsets[(n * n) / 2]);  // the centre sample carries the ground truth
  } else {
    offsets.emplace_back(0.0f, 0.0f);
  }
  return offsets;
}

DistortedRayTable BuildDistortedRays(const PinholeCamera& cam, const std::vector<Eigen::Vector2f>& offsets) {
  DistortedRayTable table;
  for (const Eigen::Vector2f& off : offsets) {
    std::vector<Eigen::Vector2f> xy(static_cast<size_t>(cam.width) * cam.height);
    tbb::parallel_for(0, cam.height, [&](int v) {
      for (int u = 0; u < cam.width; ++u) {
        const Eigen::Vector2d d((u + off.x() - cam.cx) / cam.fx, (v + off.y() - cam.cy) / cam.fy);
        xy[static_cast<size_t>(v) * cam.width + u] = cam.Undistort(d).cast<float>();
      }
    });
    table.xy_per_sample.push_back(std::move(xy));
  }
  return table;
}

RadianceView TraceView(const ViewShading& sh, const PinholeCamera& cam, const Eigen::Isometry3d& T_world_cam) {
  RadianceView out;
  out.radiance.create(cam.height, cam.width, CV_32FC1);
  out.depth.create(cam.height, cam.width, CV_32FC1);
  out.semantic.create(cam.height, cam.width, CV_8UC1);
  const Eigen::Matrix3f R = T_world_cam.linear().cast<float>();
  const Eigen::Vector3f o = T_world_cam.translation().cast<float>();
  const int tiles_x = (cam.width + kTile - 1) / kTile, tiles_y = (cam.height + kTile - 1) / kTile;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 0, tiles_x), [&](const tbb::blocked_range2d<int>& r) {
    ScopedFlushDenormals ftz;
    for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty)
      for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx) TraceTile(sh, cam, R, o, tx, ty, &out);
  });
  return out;
}

}  // namespace regolith::sim
