// The far field in the image (issue 14): looking across the tile's edge the ground goes on to the
// horizon with no crack at the seam (depth continuous, no sky below the horizon), and the sky has
// the documented gradient at the documented irradiance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "render_test_util.h"
#include "sim/render/ray_scene.h"
#include "sim/render/render_view.h"
#include "sim/render/renderer.h"
#include "terrain/terrain.h"

namespace regolith::sim {
namespace {

constexpr uint8_t kGround = static_cast<uint8_t>(terrain::SurfaceId::kGround);
constexpr uint8_t kFar = static_cast<uint8_t>(terrain::SurfaceId::kFarField);

terrain::Terrain SmallEtna() {
  terrain::TerrainConfig c = terrain::MakePresetConfig(terrain::Preset::kEtna, 11, 6.0);
  c.resolution_m = 0.05;
  c.rocks.enabled = false;  // a rock on the seam would hide it
  c.far_field.extent_m = 800.0;
  return terrain::Generate(c);
}

/// OpenCV camera at `p` looking along world +x (east), tilted down by tilt_deg.
Eigen::Isometry3d LookEast(const Eigen::Vector3d& p, double tilt_deg) {
  Eigen::Matrix3d level;
  level.col(0) = -Eigen::Vector3d::UnitY();  // image right = south
  level.col(1) = -Eigen::Vector3d::UnitZ();  // image down
  level.col(2) = Eigen::Vector3d::UnitX();   // forward
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = level * Eigen::AngleAxisd(-tilt_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = p;
  return T;
}

struct SeamView {
  RenderedView view;
  PinholeCamera cam;
  Eigen::Isometry3d T_world_cam;
};

SeamView RenderAcrossTheSeam(const terrain::Terrain& t) {
  StereoRigConfig rig = testing::SmallRig();
  rig.fx = 200.0;
  const StereoRenderer renderer(t, rig, testing::LinearConfig());
  const Eigen::Vector3d p(0.0, 0.0, t.GroundHeight(0.0, 0.0) + 0.8);  // 3 m before the edge at x = 3
  SeamView s{{}, rig.Camera(), LookEast(p, 12.0)};
  s.view = renderer.TraceRadiance(s.T_world_cam, testing::Sun(135, 30), 0);
  return s;
}

Eigen::Vector3d RayOf(const SeamView& s, int u, int v) {
  return s.T_world_cam.linear() * Eigen::Vector3d((u - s.cam.cx) / s.cam.fx, (v - s.cam.cy) / s.cam.fy, 1.0);
}

TEST(FarFieldRender, TheGroundGoesOnToTheHorizonWithNoCrackAtTheSeam) {
  const terrain::Terrain t = SmallEtna();
  const SeamView s = RenderAcrossTheSeam(t);
  int below_horizon = 0, seam_pairs = 0, far_pixels = 0;
  for (int v = 0; v < s.cam.height; ++v) {
    for (int u = 0; u < s.cam.width; ++u) {
      const uint8_t id = s.view.semantic.at<uint8_t>(v, u);
      far_pixels += id == kFar;
      const Eigen::Vector3d d = RayOf(s, u, v);
      if (d.z() / d.norm() < std::sin(-1.0 * M_PI / 180.0)) {
        ++below_horizon;
        ASSERT_NE(id, 0) << "pixel (" << u << ", " << v << ") looks 1 deg below the horizon and sees the sky";
      }
      if (v == 0) continue;
      const uint8_t above = s.view.semantic.at<uint8_t>(v - 1, u);
      if (!((id == kGround && above == kFar) || (id == kFar && above == kGround))) continue;
      ++seam_pairs;
      const float z0 = s.view.depth.at<float>(v, u), z1 = s.view.depth.at<float>(v - 1, u);
      ASSERT_LT(std::abs(z1 - z0), 0.05f * std::min(z0, z1))
          << "depth jumps across the seam at (" << u << ", " << v << "): " << z0 << " vs " << z1 << " m";
    }
  }
  EXPECT_GT(below_horizon, s.cam.width * s.cam.height / 2);
  EXPECT_GT(seam_pairs, s.cam.width / 2) << "the seam must cross the view";
  EXPECT_GT(far_pixels, s.cam.width * s.cam.height / 10);
}

TEST(FarFieldRender, WithoutTheRingTheSameViewSeesTheEdgeOfTheWorld) {
  terrain::Terrain t = SmallEtna();
  t.far_field = terrain::Mesh{};
  const SeamView s = RenderAcrossTheSeam(t);
  int sky_below = 0;
  for (int v = 0; v < s.cam.height; ++v)
    for (int u = 0; u < s.cam.width; ++u) {
      const Eigen::Vector3d d = RayOf(s, u, v);
      sky_below += d.z() / d.norm() < -0.02 && s.view.semantic.at<uint8_t>(v, u) == 0;
    }
  EXPECT_GT(sky_below, s.cam.width * 10) << "the check above would not see a missing ring";
}

TEST(FarFieldRender, SkyPixelsCarryTheGradient) {
  const terrain::Terrain t = SmallEtna();
  ASSERT_GT(t.config.sky_horizon_ratio, 1.0);
  const SeamView s = RenderAcrossTheSeam(t);
  int sky = 0;
  for (int v = 0; v < s.cam.height; ++v)
    for (int u = 0; u < s.cam.width; ++u) {
      if (s.view.semantic.at<uint8_t>(v, u) != 0) continue;
      ++sky;
      const float expected = SkyRadiance(static_cast<float>(t.config.sky_ambient),
                                         static_cast<float>(t.config.sky_horizon_ratio), RayOf(s, u, v).cast<float>());
      ASSERT_NEAR(s.view.image.at<float>(v, u), expected, 1e-6f) << "sky pixel (" << u << ", " << v << ")";
    }
  EXPECT_GT(sky, s.cam.width * 5);
}

TEST(FarFieldRender, TheSunMapOnTheRingsVerticesShadesLikeExactShadowRays) {
  const terrain::Terrain t = SmallEtna();
  StereoRigConfig rig = testing::SmallRig();
  rig.fx = 200.0;
  RenderConfig map_config = testing::LinearConfig(), ray_config = testing::LinearConfig();
  ray_config.shadows = ShadowMode::kRays;
  const StereoRenderer map_renderer(t, rig, map_config), ray_renderer(t, rig, ray_config);
  const Eigen::Isometry3d T = LookEast(Eigen::Vector3d(0.0, 0.0, t.GroundHeight(0.0, 0.0) + 0.8), 5.0);
  const Lighting low_sun = testing::Sun(80, 6, 0.0);  // low, ahead: the hills cast shadows; no sky light, so shadow is 0
  const RenderedView map = map_renderer.TraceRadiance(T, low_sun, 0), rays = ray_renderer.TraceRadiance(T, low_sun, 0);
  double diff = 0.0, sum = 0.0;
  int far = 0, shadowed = 0;
  for (int v = 0; v < rig.height; ++v)
    for (int u = 0; u < rig.width; ++u) {
      if (map.semantic.at<uint8_t>(v, u) != kFar) continue;
      const float a = map.image.at<float>(v, u), b = rays.image.at<float>(v, u);
      diff += std::abs(a - b);
      sum += b;
      ++far;
      shadowed += b == 0.0f;
    }
  ASSERT_GT(far, rig.width * rig.height / 5);
  EXPECT_GT(shadowed, far / 10) << "the low sun should leave parts of the ring in shadow";
  // Measured 0.044 (the sun map at 3 % of the distance); 0.32 with the ring always lit.
  EXPECT_LT(diff / sum, 0.1) << "the ring's vertex sun map disagrees with exact shadow rays";
}

/// Shading normal of the first hit straight down onto (x, y), and what it hit.
std::pair<Eigen::Vector3f, uint8_t> ShadingNormalBelow(const RayScene& scene, float x, float y) {
  RayPacket16 rays{};
  for (int i = 0; i < kPacketSize; ++i) {
    rays.ox[i] = x, rays.oy[i] = y, rays.oz[i] = 50.0f;
    rays.dx[i] = 0.0f, rays.dy[i] = 0.0f, rays.dz[i] = -1.0f;
    rays.tnear[i] = 0.0f, rays.tfar[i] = 1e30f;
    rays.valid[i] = i == 0 ? -1 : 0;
  }
  HitPacket16 hits;
  scene.Intersect16(rays, &hits, false);
  return {Eigen::Vector3f(hits.sx[0], hits.sy[0], hits.sz[0]), hits.semantic[0]};
}

TEST(FarFieldRender, ShadingNormalsAreContinuousAcrossTheSeam) {
  // The sun shades with the smooth normal, so a jump in it across the seam would draw the tile's
  // edge into the image. 0.5 mm either side of the east edge (x = 3 m) the ground's bilinear
  // vertex normals and the ring's interpolated corner normals must agree.
  const terrain::Terrain t = SmallEtna();
  const RayScene scene(t);
  const float edge = static_cast<float>(t.height.origin_x_m + t.height.SizeX());
  double max_deg = 0.0, sum_deg = 0.0;
  int n = 0;
  for (float y = -2.9f; y <= 2.9f; y += 0.0137f, ++n) {
    const auto [inside, id_in] = ShadingNormalBelow(scene, edge - 5e-4f, y);
    const auto [outside, id_out] = ShadingNormalBelow(scene, edge + 5e-4f, y);
    ASSERT_EQ(id_in, kGround) << "y " << y;
    ASSERT_EQ(id_out, kFar) << "y " << y;
    const double deg = std::acos(std::clamp(static_cast<double>(inside.dot(outside)), -1.0, 1.0)) * 180.0 / M_PI;
    max_deg = std::max(max_deg, deg);
    sum_deg += deg;
  }
  EXPECT_LT(max_deg, 1.0) << "mean " << sum_deg / n << " deg over " << n << " points";
}

/// Rock pixels whose surface point lies beyond the tile's edge, looking across the seam.
int RockPixelsBeyondTheTile(double rock_band_m) {
  terrain::TerrainConfig c = terrain::MakePresetConfig(terrain::Preset::kEtna, 11, 6.0);
  c.resolution_m = 0.05;
  c.far_field.extent_m = 800.0;
  c.far_field.rock_band_m = rock_band_m;
  const terrain::Terrain t = terrain::Generate(c);
  const SeamView s = RenderAcrossTheSeam(t);
  constexpr uint8_t kRock = static_cast<uint8_t>(terrain::SurfaceId::kRock);
  int beyond = 0;
  for (int v = 0; v < s.cam.height; ++v)
    for (int u = 0; u < s.cam.width; ++u) {
      if (s.view.semantic.at<uint8_t>(v, u) != kRock) continue;
      const Eigen::Vector3d p = s.T_world_cam.translation() + s.view.depth.at<float>(v, u) * RayOf(s, u, v);
      beyond += t.height.DistanceBeyond(p.x(), p.y()) > 0.2;
    }
  return beyond;
}

TEST(FarFieldRender, RocksGoOnBeyondTheTilesEdge) {
  const int with = RockPixelsBeyondTheTile(30.0), without = RockPixelsBeyondTheTile(0.0);
  EXPECT_EQ(without, 0) << "without the ring's rocks none stands beyond the edge";
  EXPECT_GT(with, 200) << "rock pixels beyond the edge";
}

TEST(FarFieldRender, InactiveLanesMayHoldAnyRay) {
  // Callers leave inactive lanes with whatever the last packet held (a sky pixel's 1e30 origin,
  // NaN). Debian's Embree, assertions on, aborted on such a lane in its AVX2 hybrid kernels
  // (`all(valid, ray.valid())`); RayScene hands Embree a harmless ray instead.
  const terrain::Terrain t = SmallEtna();
  const RayScene scene(t);
  RayPacket16 rays{};
  for (int i = 0; i < kPacketSize; ++i) {
    const bool active = i == 3;
    rays.ox[i] = active ? 0.0f : (i % 2 ? 8.7e29f : std::numeric_limits<float>::quiet_NaN());
    rays.oy[i] = active ? 0.0f : -8.8e29f;
    rays.oz[i] = active ? 10.0f : 7.2e28f;
    rays.dx[i] = 0.0f, rays.dy[i] = 0.0f, rays.dz[i] = active ? -1.0f : std::numeric_limits<float>::infinity();
    rays.tnear[i] = 1e-3f, rays.tfar[i] = 1e30f;
    rays.valid[i] = active ? -1 : 0;
  }
  uint8_t occluded[kPacketSize];
  scene.Occluded16(rays, occluded, true);
  for (int i = 0; i < kPacketSize; ++i) EXPECT_EQ(occluded[i], i == 3 ? 1 : 0) << "lane " << i;
  for (int i = 0; i < kPacketSize; ++i) rays.valid[i] = 0;  // a packet of sky pixels only
  scene.Occluded16(rays, occluded, true);
  HitPacket16 hits;
  scene.Intersect16(rays, &hits, false);
  for (int i = 0; i < kPacketSize; ++i) EXPECT_EQ(hits.semantic[i], 0) << "lane " << i;
}

TEST(SkyRadiance, HasTheHorizonRatioAndGivesAHorizontalSurfaceTheAmbientIrradiance) {
  for (const float ratio : {1.0f, 2.5f, 0.5f}) {
    const float ambient = 0.08f;
    const float zenith = SkyRadiance(ambient, ratio, Eigen::Vector3f::UnitZ());
    const float horizon = SkyRadiance(ambient, ratio, Eigen::Vector3f(1.0f, 2.0f, 0.0f));
    EXPECT_NEAR(horizon / zenith, ratio, 1e-5f * ratio);
    EXPECT_EQ(SkyRadiance(ambient, ratio, Eigen::Vector3f(1.0f, 0.0f, -0.5f)), horizon) << "below: the horizon's";
    // E = ∫ L(μ) μ dω = 2π ∫₀¹ L(μ) μ dμ (midpoint rule).
    const int n = 20000;
    double e = 0.0;
    for (int i = 0; i < n; ++i) {
      const double mu = (i + 0.5) / n;
      const Eigen::Vector3f d(static_cast<float>(std::sqrt(1.0 - mu * mu)), 0.0f, static_cast<float>(mu));
      e += SkyRadiance(ambient, ratio, d) * mu / n;
    }
    EXPECT_NEAR(2.0 * M_PI * e, ambient, 1e-5) << "ratio " << ratio;
  }
}

}  // namespace
}  // namespace regolith::sim
