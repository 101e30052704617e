// Shading fidelity (issue 12): a smooth surface shades smoothly whatever its triangulation.
// Facet discontinuities on an analytic paraboloid and an analytic sphere rock, the same terrain at
// grid 2 cm and 4 cm, and left/right photometric consistency of far ground.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render_test_util.h"
#include "sim/render/renderer.h"
#include "terrain/terrain.h"

namespace regolith::sim {
namespace {

constexpr uint8_t kGround = static_cast<uint8_t>(terrain::SurfaceId::kGround);
constexpr uint8_t kRock = static_cast<uint8_t>(terrain::SurfaceId::kRock);
// Measured on the lunar low-sun view with facet shading (before issue 12) and after:
// grid 2 vs 4 cm 0.150 -> 0.043, far-ground left/right 0.41 -> 0.011 (mean |dL| / mean L).
constexpr double kGridBound = 0.06;
constexpr double kFarBound = 0.1;

/// A close-up rig: 200x150 px, f = 400 px.
StereoRigConfig CloseRig() {
  StereoRigConfig rig;
  rig.width = 200;
  rig.height = 150;
  rig.fx = 400.0;
  return rig;
}

/// World point seen at pixel (u, v) of a LookDown camera at `eye` with z-depth z.
Eigen::Vector3d LookDownPoint(const PinholeCamera& cam, const Eigen::Vector3d& eye, int u, int v, double z) {
  return eye + Eigen::Vector3d(z * (u - cam.cx) / cam.fx, -z * (v - cam.cy) / cam.fy, -z);
}

/// Largest radiance jump between 4-neighbours that are both in `mask`, relative to the mean
/// radiance in the mask.
double LargestRelativeJump(const cv::Mat& radiance, const cv::Mat& mask) {
  double largest = 0.0, sum = 0.0;
  int n = 0;
  for (int v = 0; v + 1 < radiance.rows; ++v)
    for (int u = 0; u + 1 < radiance.cols; ++u) {
      if (!mask.at<uint8_t>(v, u)) continue;
      const float L = radiance.at<float>(v, u);
      sum += L;
      ++n;
      if (mask.at<uint8_t>(v, u + 1)) largest = std::max(largest, std::abs(double(radiance.at<float>(v, u + 1)) - L));
      if (mask.at<uint8_t>(v + 1, u)) largest = std::max(largest, std::abs(double(radiance.at<float>(v + 1, u)) - L));
    }
  return n > 0 ? largest / (sum / n) : 0.0;
}

TEST(SmoothShading, ParaboloidUnderGrazingSunHasNoFacetSteps) {
  // Dome z = -c (x² + y²) on a 2 cm grid; sun 10° above the eastern horizon lights its east flank.
  const double c = 0.5, albedo = 0.2;
  const terrain::Terrain t = testing::MakeTerrain(4.0, 0.02, [&](double x, double y) { return -c * (x * x + y * y); }, albedo);
  const StereoRigConfig rig = CloseRig();
  const StereoRenderer renderer(t, rig, testing::LinearConfig(Brdf::kLambert));
  const Lighting sun = testing::Sun(90, 10, 0.0);
  const Eigen::Vector3d eye(0.25, 0.05, 0.6), l = sun.SunDirectionWorld();
  const RenderedView view = renderer.TraceRadiance(testing::LookDown(eye), sun, 0);
  const PinholeCamera cam = rig.Camera();
  // The smooth surface's own radiance (a/π n·l) at every hit, and the mask of well-lit pixels.
  cv::Mat mask(cam.height, cam.width, CV_8UC1, cv::Scalar(0)), analytic(cam.height, cam.width, CV_32FC1, cv::Scalar(0));
  double worst_abs = 0.0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      if (view.semantic.at<uint8_t>(v, u) != kGround) continue;
      const Eigen::Vector3d p = LookDownPoint(cam, eye, u, v, view.depth.at<float>(v, u));
      const double cos_i = Eigen::Vector3d(2 * c * p.x(), 2 * c * p.y(), 1.0).normalized().dot(l);
      analytic.at<float>(v, u) = static_cast<float>(albedo / M_PI * cos_i);
      if (cos_i < 0.1) continue;
      mask.at<uint8_t>(v, u) = 1;
      worst_abs = std::max(worst_abs, std::abs(view.image.at<float>(v, u) / analytic.at<float>(v, u) - 1.0));
    }
  ASSERT_GT(cv::countNonZero(mask), cam.width * cam.height / 2) << "the lit flank must fill the view";
  const double smooth_jump = LargestRelativeJump(analytic, mask), jump = LargestRelativeJump(view.image, mask);
  // Flat triangles step by ~2c·2 cm in slope at every edge (~4 % here); smooth normals change by
  // the surface's own ~0.3 % per pixel.
  EXPECT_LT(jump, 2.0 * smooth_jump + 0.003) << "largest neighbour jump " << jump << " vs smooth " << smooth_jump;
  EXPECT_LT(worst_abs, 0.01) << "radiance against the analytic paraboloid's";
}

TEST(SmoothShading, BumpLeaksNoLightPastTheTerminator) {
  // The dome again, now with a strong micro-relief bump (slopes ~0.5), seen over the terminator
  // of its smooth surface. The sun map, sampled on the vertices of the convex dome, still sees the
  // sun a little past the terminator; bumped normals there face the sun. Neither may light it.
  const double c = 0.5;
  terrain::Terrain t = testing::MakeTerrain(4.0, 0.02, [&](double x, double y) { return -c * (x * x + y * y); }, 0.2);
  terrain::FbmRelief bump;
  bump.seed = 3;
  bump.wavelength_m = 0.5f;
  bump.scale_m = 0.1f;
  t.micro_relief = terrain::MicroRelief(bump);
  const StereoRigConfig rig = CloseRig();
  const StereoRenderer renderer(t, rig, testing::LinearConfig(Brdf::kLambert));
  const Lighting sun = testing::Sun(90, 10, 0.0);
  const Eigen::Vector3d l = sun.SunDirectionWorld();
  const Eigen::Vector3d eye(-std::tan(sun.sun_elevation_rad) / (2 * c * std::cos(sun.sun_elevation_rad)), 0.0, 0.6);
  const RenderedView view = renderer.TraceRadiance(testing::LookDown(eye), sun, 0);
  const PinholeCamera cam = rig.Camera();
  int beyond = 0, leaking = 0, lit = 0, facing = 0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      if (view.semantic.at<uint8_t>(v, u) != kGround) continue;
      const Eigen::Vector3d p = LookDownPoint(cam, eye, u, v, view.depth.at<float>(v, u));
      const double cos_i = Eigen::Vector3d(2 * c * p.x(), 2 * c * p.y(), 1.0).normalized().dot(l);
      const float L = view.image.at<float>(v, u);
      if (cos_i < -0.01) {
        ++beyond;
        leaking += L > 0.0f;
      } else if (cos_i > 0.05) {
        ++facing;
        lit += L > 0.0f;
      }
    }
  ASSERT_GT(beyond, 3000) << "the dark side must be in view";
  ASSERT_GT(facing, 3000) << "the lit side must be in view";
  EXPECT_EQ(leaking, 0) << "pixels lit where the smooth surface faces away from the sun";
  EXPECT_GT(lit, facing / 4) << "the bump shades the lit side, it does not black it out";
}

/// A UV sphere of unit diameter resting on its base point (origin at the bottom), outward faces,
/// one vertex at each pole.
terrain::Mesh UnitSphere(int rings, int segments) {
  terrain::Mesh m;
  m.vertices.emplace_back(0.0f, 0.0f, 1.0f);  // north pole: index 0
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double th = M_PI * r / rings, ph = 2 * M_PI * s / segments;
      m.vertices.emplace_back(0.5 * std::sin(th) * std::cos(ph), 0.5 * std::sin(th) * std::sin(ph), 0.5 + 0.5 * std::cos(th));
    }
  m.vertices.emplace_back(0.0f, 0.0f, 0.0f);  // south pole: the last index
  const int south = static_cast<int>(m.vertices.size()) - 1;
  const auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.triangles.emplace_back(0, ring(1, s), ring(1, s + 1));
    m.triangles.emplace_back(south, ring(rings - 1, s + 1), ring(rings - 1, s));
    for (int r = 1; r + 1 < rings; ++r) {
      m.triangles.emplace_back(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
      m.triangles.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
    }
  }
  return m;
}

TEST(SmoothShading, RockSphereShadesLikeTheSphereNotItsFacets) {
  terrain::Terrain t = testing::MakeTerrain(4.0, 0.02, [](double, double) { return 0.0; }, 0.2);
  t.rock_prototypes.push_back(UnitSphere(12, 24));  // ~15° facets
  terrain::RockInstance rock;
  rock.T_world_rock = Eigen::Translation3f(0.0f, 0.0f, 0.0f) * Eigen::Scaling(0.6f);
  rock.center_world = Eigen::Vector3d::Zero();
  rock.diameter_m = 0.6;
  rock.albedo = 0.2f;
  t.rocks.push_back(rock);
  const StereoRigConfig rig = CloseRig();
  const StereoRenderer renderer(t, rig, testing::LinearConfig(Brdf::kLambert));
  const Lighting sun = testing::Sun(90, 35, 0.0);
  const Eigen::Vector3d eye(0.0, 0.0, 1.4), centre(0.0, 0.0, 0.3), l = sun.SunDirectionWorld();
  const RenderedView view = renderer.TraceRadiance(testing::LookDown(eye), sun, 0);
  const PinholeCamera cam = rig.Camera();
  cv::Mat mask(cam.height, cam.width, CV_8UC1, cv::Scalar(0));
  double worst_abs = 0.0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      if (view.semantic.at<uint8_t>(v, u) != kRock) continue;
      const Eigen::Vector3d n = (LookDownPoint(cam, eye, u, v, view.depth.at<float>(v, u)) - centre).normalized();
      if (n.dot(l) < 0.25 || n.z() < 0.5) continue;  // well lit, seen at less than 60°
      mask.at<uint8_t>(v, u) = 1;
      const double e = std::abs(view.image.at<float>(v, u) / (0.2 / M_PI * n.dot(l)) - 1.0);
      worst_abs = std::max(worst_abs, e);
    }
  ASSERT_GT(cv::countNonZero(mask), 2000) << "the lit cap must be in view";
  const double jump = LargestRelativeJump(view.image, mask);
  // 15° facets step cos i by ~0.2 at their edges; interpolated normals change ~0.5 % per pixel.
  EXPECT_LT(jump, 0.03) << "largest neighbour jump on the sphere";
  EXPECT_LT(worst_abs, 0.05) << "radiance against the analytic sphere's";
}

/// The lunar low-sun view of issue 12 (seed 5, body at (1, 2), yaw 60°): left camera pose.
Eigen::Isometry3d LunarLowSunLeft(const terrain::Terrain& t, const StereoRigConfig& rig) {
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  T_world_body.linear() = Eigen::AngleAxisd(60.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_body.translation() = Eigen::Vector3d(1.0, 2.0, t.GroundHeight(1.0, 2.0) + 0.3);
  return T_world_body * rig.T_body_left();
}

terrain::Terrain Lunar(double size_m, double resolution_m, bool rocks) {
  terrain::TerrainConfig config = terrain::MakePresetConfig(terrain::Preset::kLunar, 5, size_m);
  config.resolution_m = resolution_m;
  config.rocks.enabled = rocks;
  return terrain::Generate(config);
}

TEST(SmoothShading, GridTwoAndFourCentimetresGiveNearlyTheSameImage) {
  const StereoRigConfig rig;
  const Lighting sun = testing::Sun(135, 20, 0.0);
  const terrain::Terrain fine = Lunar(12.0, 0.02, false), coarse = Lunar(12.0, 0.04, false);
  const StereoRenderer r_fine(fine, rig, testing::LinearConfig(Brdf::kHapke));
  const StereoRenderer r_coarse(coarse, rig, testing::LinearConfig(Brdf::kHapke));
  const Eigen::Isometry3d T = LunarLowSunLeft(fine, rig);
  const RenderedView a = r_fine.TraceRadiance(T, sun, 0), b = r_coarse.TraceRadiance(T, sun, 0);
  double diff = 0.0, sum = 0.0;
  int n = 0;
  for (int v = 0; v < rig.height; ++v)
    for (int u = 0; u < rig.width; ++u) {
      const float z = a.depth.at<float>(v, u);
      if (a.semantic.at<uint8_t>(v, u) != kGround || b.semantic.at<uint8_t>(v, u) != kGround || z <= 0.0f || z > 5.0f)
        continue;
      diff += std::abs(a.image.at<float>(v, u) - b.image.at<float>(v, u));
      sum += a.image.at<float>(v, u);
      ++n;
    }
  ASSERT_GT(n, rig.width * rig.height / 4);
  const double relative = diff / sum;
  EXPECT_LT(relative, kGridBound) << "mean absolute radiance difference relative to the mean radiance";
}

float Bilinear(const cv::Mat& img, double u, double v) {
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  const float fu = static_cast<float>(u - u0), fv = static_cast<float>(v - v0);
  return (1 - fv) * ((1 - fu) * img.at<float>(v0, u0) + fu * img.at<float>(v0, u0 + 1)) +
         fv * ((1 - fu) * img.at<float>(v0 + 1, u0) + fu * img.at<float>(v0 + 1, u0 + 1));
}

TEST(SmoothShading, FarGroundLooksTheSameFromTheLeftAndTheRight) {
  const StereoRigConfig rig;
  const terrain::Terrain t = Lunar(30.0, 0.02, true);
  const StereoRenderer renderer(t, rig, testing::LinearConfig(Brdf::kHapke));
  const Lighting sun = testing::Sun(135, 20, 0.0);
  const Eigen::Isometry3d T_world_left = LunarLowSunLeft(t, rig);
  const RenderedView left = renderer.TraceRadiance(T_world_left, sun, 0);
  const RenderedView right = renderer.TraceRadiance(T_world_left * rig.T_right_left().inverse(), sun, 1);
  const double fb = rig.fx * rig.baseline_m;
  double diff = 0.0, sum = 0.0;
  int n = 0;
  for (int v = 0; v + 1 < rig.height; ++v)
    for (int u = 0; u < rig.width; ++u) {
      const float z = left.depth.at<float>(v, u);
      const double ur = u - fb / z;
      if (left.semantic.at<uint8_t>(v, u) != kGround || z <= 8.0f || ur < 0.0 || ur > rig.width - 2) continue;
      // The same surface point: the right camera's depth agrees (no occlusion edge).
      if (std::abs(Bilinear(right.depth, ur, v) - z) > 0.01 * z) continue;
      diff += std::abs(left.image.at<float>(v, u) - Bilinear(right.image, ur, v));
      sum += left.image.at<float>(v, u);
      ++n;
    }
  ASSERT_GT(n, 5000) << "far ground must be in view";
  const double relative = diff / sum;
  EXPECT_LT(relative, kFarBound) << "left/right photometric difference beyond 8 m";
}

}  // namespace
}  // namespace regolith::sim
