#include "sim/render/render_view.h"

#include <tbb/blocked_range2d.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/render/hash_random.h"
#include "sim/render/packet_layout.h"
#include "sim/render/stage_clock.h"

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

float AlbedoAt(const terrain::Terrain& terrain, uint8_t semantic, int32_t rock, const Eigen::Vector3f& p,
               float footprint_m) {
  switch (static_cast<terrain::SurfaceId>(semantic)) {
    case terrain::SurfaceId::kRock: return terrain.albedo.RockAt(p, terrain.rocks[rock].albedo, footprint_m);
    case terrain::SurfaceId::kWall: return terrain.wall_albedo;
    default: return terrain.albedo.At(p, footprint_m);
  }
}

constexpr float kFarStretchM = 10.0f;  // see Surface()

/// 0 on the tile's edge, rising to 1 at kFarStretchM beyond it (Chebyshev distance).
float FarFieldWeight(const terrain::Terrain& terrain, const Eigen::Vector3f& p) {
  return std::clamp(static_cast<float>(terrain.height.DistanceBeyond(p.x(), p.y())) / kFarStretchM, 0.0f, 1.0f);
}

/// The shading frame of one hit: the macro normal (smooth, or the facet's for flat shading), the
/// normal the BRDF sees (macro + micro-relief bump on the ground) and the albedo.
struct SurfacePoint {
  Eigen::Vector3f p, v, macro, n;
  float albedo;
};

SurfacePoint Surface(const ViewShading& sh, const RayPacket16& rays, const HitPacket16& hits, int i,
                     float footprint_per_depth) {
  const Eigen::Vector3f d(rays.dx[i], rays.dy[i], rays.dz[i]);
  SurfacePoint s;
  const float d_norm = d.norm();
  s.p = Eigen::Vector3f(rays.ox[i], rays.oy[i], rays.oz[i]) + hits.t[i] * d;
  s.v = -d / d_norm;
  if (!sh.smooth_shading) {
    s.macro = s.n = Eigen::Vector3f(hits.nx[i], hits.ny[i], hits.nz[i]);
    s.albedo = AlbedoAt(*sh.terrain, hits.semantic[i], hits.rock[i], s.p, 0.0f);
    return s;
  }
  s.macro = s.n = Eigen::Vector3f(hits.sx[i], hits.sy[i], hits.sz[i]);
  // Sample spacing: the pixel's footprint (over the supersampling) across the ray at this range.
  // Not stretched by foreshortening: that would also blur detail across the view, which stereo
  // matching needs, to remove what aliases only along it.
  const float cos_e = s.macro.dot(s.v);
  float footprint = hits.t[i] * footprint_per_depth / d_norm;
  // The far field is seen at grazing angles: there the footprint stretches along the view as well
  // (fading in over kFarStretchM beyond the tile, so the seam keeps the tile's detail), or the
  // albedo's cells alias into moiré towards the horizon.
  const bool far = hits.semantic[i] == static_cast<uint8_t>(terrain::SurfaceId::kFarField);
  if (far) footprint *= 1.0f + FarFieldWeight(*sh.terrain, s.p) * (1.0f / std::max(cos_e, 0.05f) - 1.0f);
  s.albedo = AlbedoAt(*sh.terrain, hits.semantic[i], hits.rock[i], s.p, footprint);
  const bool ground = far || hits.semantic[i] == static_cast<uint8_t>(terrain::SurfaceId::kGround);
  if (!ground) return s;
  Eigen::Vector2f slope = Eigen::Vector2f::Zero();  // the bump's height gradient (dz/dx, dz/dy)
  bool bumped = false;
  if (sh.terrain->micro_relief.octaves() > 0) {
    slope = sh.terrain->micro_relief.Slope(s.p.x(), s.p.y(), footprint);
    bumped = true;
  }
  TrackPoint track;
  if (sh.tracks && !far && sh.tracks->At(s.p.x(), s.p.y(), sh.now_s, &track)) {
    s.albedo *= sh.track_shape.albedo_factor;
    slope += TrackSlope(sh.track_shape, sh.tracks->width_m(), track, footprint);
    bumped = true;
  }
  if (!bumped) return s;
  const float iz = 1.0f / s.macro.z();  // macro = (-gx, -gy, 1)/k: add the bump's slope to g
  s.n = Eigen::Vector3f(s.macro.x() * iz - slope.x(), s.macro.y() * iz - slope.y(), 1.0f).normalized();
  // A bump may not turn the surface away from the viewer (it would shade as limb brightening).
  const float floor_e = 0.5f * std::max(cos_e, 0.0f), e = s.n.dot(s.v);
  if (e < floor_e) s.n = (s.n + (floor_e - e) * s.v).normalized();
  return s;
}

/// Shadow-terminator term for a shading normal n tilted from the surface's macro normal m
/// (Chiang, Li & Burley 2019): no light where m faces away from the sun, and n's extra light
/// near m's terminator fades smoothly, so bumps and interpolated normals cannot leak light.
inline float TerminatorTerm(const Eigen::Vector3f& m, const Eigen::Vector3f& n, const Eigen::Vector3f& l) {
  const float cm = m.dot(l), cn = n.dot(l);
  if (cm <= 0.0f) return 0.0f;
  const float g = std::min(1.0f, cm / (cn * std::max(m.dot(n), 1e-3f)));
  return g * (1.0f + g * (1.0f - g));  // -g³ + g² + g
}

/// An inactive lane that still holds finite data: garbage (NaN) lanes can stall Embree's traversal.
void ClearLane(const Eigen::Vector3f& l, int i, RayPacket16* rays) {
  rays->ox[i] = rays->oy[i] = rays->oz[i] = 0.0f;
  rays->dx[i] = l.x(); rays->dy[i] = l.y(); rays->dz[i] = l.z();
  rays->tnear[i] = 0.0f;
  rays->tfar[i] = -1.0f;
  rays->valid[i] = 0;
}

void SetLane(const Eigen::Vector3f& o, const Eigen::Vector3f& d, int i, RayPacket16* rays) {
  rays->ox[i] = o.x(); rays->oy[i] = o.y(); rays->oz[i] = o.z();
  rays->dx[i] = d.x(); rays->dy[i] = d.y(); rays->dz[i] = d.z();
  rays->tnear[i] = 1e-4f;
  rays->tfar[i] = std::numeric_limits<float>::infinity();
  rays->valid[i] = -1;
}

/// The direction of lane i's sun ray: towards the sun, jittered over its disc for soft shadows.
Eigen::Vector3f SunRayDirection(const ViewShading& sh, const PacketPixels& px, int i, int sample) {
  if (!(sh.sun_radius_rad > 0.0f)) return sh.sun_dir;
  const uint64_t h = HashCombine(sh.jitter_key, (static_cast<uint64_t>(px.v[i]) << 32 | px.u[i]) * 64 + sample);
  return JitterSunDirection(sh.sun_dir, sh.sun_radius_rad, UnitFloat(h), UnitFloat(h << 24));
}

/// Shades one packet of hits: BRDF · sun visibility + sky ambient. Ground visibility comes from
/// the sun map when there is one; everything else casts one (jittered) shadow ray. With a rover,
/// a sun ray that passes near its body is also tested against the body, in the body's frame.
void ShadePacket(const ViewShading& sh, const RayPacket16& rays, const HitPacket16& hits, const PacketPixels& px,
                 int sample, float footprint_per_depth, float radiance[kPacketSize], double* shadow_ticks) {
  alignas(64) RayPacket16 shadow;
  alignas(64) RayPacket16 rover;
  float direct[kPacketSize], visibility[kPacketSize];
  bool any_ray = false, any_rover = false;
  const Eigen::Vector3f& l = sh.sun_dir;
  for (int i = 0; i < kPacketSize; ++i) {
    ClearLane(l, i, &shadow);
    if (sh.rover) ClearLane(l, i, &rover);  // read only when a lane was set (any_rover)
    direct[i] = visibility[i] = radiance[i] = 0.0f;
    if (!px.valid[i]) continue;
    if (hits.semantic[i] == 0) {
      radiance[i] = SkyRadiance(sh.sky_ambient, sh.sky_horizon_ratio, Eigen::Vector3f(rays.dx[i], rays.dy[i], rays.dz[i]));
      continue;
    }
    const SurfacePoint s = Surface(sh, rays, hits, i, footprint_per_depth);
    const ShadeGeometry g{s.n.dot(l), s.n.dot(s.v), l.dot(s.v)};
    // Sky: a Lambertian term with the view factor (1 + n_z)/2 of a uniform sky hemisphere.
    radiance[i] = s.albedo * kInvPi * sh.sky_ambient * 0.5f * (1.0f + s.n.z());
    if (g.cos_i <= 0.0f) continue;  // attached shadow: no ray needed
    direct[i] = sh.reflectance->Eval(s.albedo, g);
    // The bump may not light what the smooth surface turns away from the sun. Cast shadows stay
    // geometric: the sun map (sampled on the true vertices) or a shadow ray from the facet.
    if (sh.smooth_shading) direct[i] *= TerminatorTerm(s.macro, s.n, l);
    if (direct[i] <= 0.0f) continue;
    const bool ground = hits.semantic[i] == static_cast<uint8_t>(terrain::SurfaceId::kGround);
    const bool from_map = sh.sun_map && (ground || hits.far_prim[i] >= 0);
    if (from_map) {
      visibility[i] = ground ? sh.sun_map->At(s.p.x(), s.p.y())
                             : sh.sun_map->AtFarField(hits.far_prim[i], hits.far_u[i], hits.far_v[i]);
      if (!sh.rover) continue;
    }
    const Eigen::Vector3f ld = SunRayDirection(sh, px, i, sample);
    const Eigen::Vector3f ng(hits.nx[i], hits.ny[i], hits.nz[i]);
    const Eigen::Vector3f o = s.p + 1e-3f * ng;  // 1 mm off the facet against self-intersection
    if (sh.rover && RayMeetsSphere(o, ld, sh.rover->sphere_world)) {
      SetLane(sh.rover->R_body_world * o + sh.rover->t_body_world, sh.rover->R_body_world * ld, i, &rover);
      any_rover = true;
    }
    if (from_map) continue;
    SetLane(o, ld, i, &shadow);
    visibility[i] = 1.0f;
    any_ray = true;
  }
  if (!any_ray && !any_rover) {
    for (int i = 0; i < kPacketSize; ++i) radiance[i] += direct[i] * visibility[i];
    return;
  }
  uint8_t occluded[kPacketSize] = {0}, by_rover[kPacketSize] = {0};
  const uint64_t t0 = StageTicks();
  if (any_ray) sh.scene->Occluded16(shadow, occluded, true);
  if (any_rover) sh.scene->OccludedByRover16(rover, by_rover);
  *shadow_ticks += static_cast<double>(StageTicks() - t0);
  for (int i = 0; i < kPacketSize; ++i)
    if (!occluded[i] && !by_rover[i]) radiance[i] += direct[i] * visibility[i];
}

void WriteTruth(const HitPacket16& hits, const PacketPixels& px, RadianceView* out) {
  for (int i = 0; i < kPacketSize; ++i) {
    if (!px.valid[i]) continue;
    const bool hit = hits.semantic[i] != 0;
    out->depth.at<float>(px.v[i], px.u[i]) = hit ? hits.t[i] : 0.0f;  // t = z-depth (ray z = 1)
    out->semantic.at<uint8_t>(px.v[i], px.u[i]) = hits.semantic[i];
  }
}

/// Ticks per stage on one thread (stage_clock.h); converted to wall seconds per view.
struct StageTickSums {
  double primary = 0.0, shading = 0.0, shadows = 0.0, far_field = 0.0;
};

/// Fraction of the packet's active lanes that hit the far-field ring.
float FarFieldShare(const HitPacket16& hits, const PacketPixels& px) {
  int active = 0, far = 0;
  for (int i = 0; i < kPacketSize; ++i) {
    if (!px.valid[i]) continue;
    ++active;
    far += hits.semantic[i] == static_cast<uint8_t>(terrain::SurfaceId::kFarField) ? 1 : 0;
  }
  return active > 0 ? static_cast<float>(far) / active : 0.0f;
}

void TraceTile(const ViewShading& sh, const PinholeCamera& cam, const Eigen::Matrix3f& R, const Eigen::Vector3f& o,
               int tx, int ty, RadianceView* out, StageTickSums* ticks) {
  const int n_total = static_cast<int>(sh.offsets.size());
  const bool centre_shaded = n_total == sh.shading_samples;  // odd n: sample 0 is the centre
  const float inv_n = 1.0f / static_cast<float>(sh.shading_samples);
  // Footprint of one shading sample per metre of z-depth on the optical axis: 1 / (f · n).
  const float footprint_per_depth = 1.0f / (static_cast<float>(cam.fx) * std::sqrt(static_cast<float>(sh.shading_samples)));
  alignas(64) RayPacket16 rays;
  alignas(64) HitPacket16 hits;
  for (int part = 0; part < packet_layout::kPacketsPerTile; ++part) {
    const PacketPixels px = PixelsOf(cam, tx, ty, part);
    if (px.valid[0] == 0) continue;  // the whole packet lies below the image
    float acc[kPacketSize] = {0.0f};
    for (int s = 0; s < n_total; ++s) {
      const uint64_t t0 = StageTicks();
      MakePrimary(sh, cam, R, o, s, px, &rays);
      sh.scene->Intersect16(rays, &hits, true);
      if ((centre_shaded && s == 0) || s == sh.shading_samples) WriteTruth(hits, px, out);
      const uint64_t t1 = StageTicks();
      const float far = FarFieldShare(hits, px);
      ticks->primary += (1.0f - far) * static_cast<double>(t1 - t0);
      ticks->far_field += far * static_cast<double>(t1 - t0);
      if (s >= sh.shading_samples) continue;
      float radiance[kPacketSize];
      double shadow_ticks = 0.0;
      ShadePacket(sh, rays, hits, px, s, footprint_per_depth, radiance, &shadow_ticks);
      const double shade = static_cast<double>(StageTicks() - t1) - shadow_ticks;
      ticks->shading += (1.0f - far) * shade;
      ticks->far_field += far * shade;
      ticks->shadows += shadow_ticks;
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

float SkyRadiance(float sky_ambient, float horizon_ratio, const Eigen::Vector3f& d) {
  const float mu = std::max(d.z() / d.norm(), 0.0f), k = horizon_ratio - 1.0f;
  const float zenith = sky_ambient * kInvPi / (1.0f + k / 6.0f);
  return zenith * (1.0f + k * (1.0f - mu) * (1.0f - mu));
}

RadianceView TraceView(const ViewShading& sh, const PinholeCamera& cam, const Eigen::Isometry3d& T_world_cam) {
  RadianceView out;
  out.radiance.create(cam.height, cam.width, CV_32FC1);
  out.depth.create(cam.height, cam.width, CV_32FC1);
  out.semantic.create(cam.height, cam.width, CV_8UC1);
  const Eigen::Matrix3f R = T_world_cam.linear().cast<float>();
  const Eigen::Vector3f o = T_world_cam.translation().cast<float>();
  const int tiles_x = (cam.width + kTile - 1) / kTile, tiles_y = (cam.height + kTile - 1) / kTile;
  const StageWallClock wall;
  tbb::enumerable_thread_specific<StageTickSums> per_thread;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 0, tiles_x), [&](const tbb::blocked_range2d<int>& r) {
    ScopedFlushDenormals ftz;
    StageTickSums& ticks = per_thread.local();
    for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty)
      for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx) TraceTile(sh, cam, R, o, tx, ty, &out, &ticks);
  });
  const StageTickSums sum = per_thread.combine([](StageTickSums a, const StageTickSums& b) {
    a.primary += b.primary;
    a.shading += b.shading;
    a.shadows += b.shadows;
    a.far_field += b.far_field;
    return a;
  });
  // The view's wall time split in proportion to the ticks each stage took on every thread.
  const double total = sum.primary + sum.shading + sum.shadows + sum.far_field;
  const double per_tick = total > 0.0 ? wall.Seconds() / total : 0.0;
  out.times.primary_s = sum.primary * per_tick;
  out.times.shading_s = sum.shading * per_tick;
  out.times.shadows_s = sum.shadows * per_tick;
  out.times.far_field_s = sum.far_field * per_tick;
  return out;
}

}  // namespace regolith::sim
