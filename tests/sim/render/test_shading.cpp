// Shading: Lambert radiance ratio between two slopes = cosine ratio; BRDF sanity; a rock's shadow
// falls where the sun direction says (sun map and per-pixel shadow rays).
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_util.h"
#include "sim/render/renderer.h"
#include "sim/render/shading.h"

namespace regolith::sim {
namespace {

TEST(Shading, LambertRatioBetweenTwoSlopesIsTheCosineRatio) {
  // A roof along y: slope s1 for x < 0, s2 for x > 0, kink on a grid line (planar cells).
  const double s1 = 0.35, s2 = -0.2, albedo = 0.3;
  const terrain::Terrain t = testing::MakeTerrain(8.0, 0.1, [&](double x, double) { return x < 0 ? s1 * x : s2 * x; }, albedo);
  const StereoRenderer renderer(t, testing::SmallRig(), testing::LinearConfig(Brdf::kLambert));
  const Lighting sun = testing::Sun(60, 50, 0.0);
  const RenderedView view = renderer.TraceRadiance(testing::LookDown({0, 0, 3}), sun, 0);
  const Eigen::Vector3d l = sun.SunDirectionWorld();
  const Eigen::Vector3d n1 = Eigen::Vector3d(-s1, 0, 1).normalized(), n2 = Eigen::Vector3d(-s2, 0, 1).normalized();
  // Looking down from x = 0: the left image half sees slope 1, the right half slope 2.
  const float L1 = view.image.at<float>(60, 30), L2 = view.image.at<float>(60, 130);
  EXPECT_NEAR(L1 / L2, n1.dot(l) / n2.dot(l), 1e-4) << "L1 " << L1 << " L2 " << L2;
  EXPECT_NEAR(L1, albedo / M_PI * n1.dot(l), 1e-5) << "absolute Lambert radiance a/π·cos i";
}

TEST(Shading, BrdfsArePositiveFiniteAndBehave) {
  for (Brdf b : {Brdf::kLambert, Brdf::kOrenNayar, Brdf::kLommelSeeliger, Brdf::kHapke}) {
    const Reflectance r(b, BrdfParams{});
    for (float ci = 0.05f; ci <= 1.0f; ci += 0.1f)
      for (float ce = 0.05f; ce <= 1.0f; ce += 0.1f) {
        const float L = r.Eval(0.15f, {ci, ce, 0.3f});
        EXPECT_TRUE(std::isfinite(L) && L > 0.0f) << BrdfName(b) << " cos_i " << ci << " cos_e " << ce;
      }
    EXPECT_EQ(r.Eval(0.15f, {-0.1f, 0.5f, 0.0f}), 0.0f) << BrdfName(b) << ": unlit facing away";
  }
  // Hapke opposition surge: brighter at zero phase than at 20° with the same cosines.
  const Reflectance hapke(Brdf::kHapke, BrdfParams{});
  EXPECT_GT(hapke.Eval(0.2f, {0.8f, 0.8f, 1.0f}), 1.3f * hapke.Eval(0.2f, {0.8f, 0.8f, std::cos(0.35f)}));
  // Lommel–Seeliger has no limb darkening: at mu0 = mu it does not depend on the cosine.
  const Reflectance ls(Brdf::kLommelSeeliger, BrdfParams{});
  EXPECT_NEAR(ls.Eval(0.2f, {0.3f, 0.3f, 1.0f}), ls.Eval(0.2f, {0.9f, 0.9f, 1.0f}), 1e-6);
  // Oren–Nayar with sigma = 0 is Lambert.
  BrdfParams smooth;
  smooth.oren_nayar_sigma_rad = 0.0;
  EXPECT_NEAR(Reflectance(Brdf::kOrenNayar, smooth).Eval(0.2f, {0.6f, 0.7f, 0.2f}),
              Reflectance(Brdf::kLambert, smooth).Eval(0.2f, {0.6f, 0.7f, 0.2f}), 1e-7);
}

class RockShadow : public ::testing::TestWithParam<ShadowMode> {};

TEST_P(RockShadow, FallsWhereTheSunDirectionSays) {
  terrain::Terrain t = testing::MakeTerrain(6.0, 0.02, [](double, double) { return 0.0; }, 0.25);
  const double side = 0.4;
  testing::AddCubeRock(&t, 0.0, 0.0, 0.0, side, 0.2f);
  RenderConfig config = testing::LinearConfig();
  config.shadows = GetParam();
  const StereoRenderer renderer(t, testing::SmallRig(), config);
  // Sun in the east-north-east at 40°: the shadow of the cube's top edge lands at distance
  // H / tan(el) towards the west-south-west.
  const Lighting sun = testing::Sun(70, 40, 0.0);
  const RenderedView view = renderer.TraceRadiance(testing::LookDown({-0.5, 0.0, 4.0}), sun, 0);
  const Eigen::Vector3d l = sun.SunDirectionWorld();
  const Eigen::Vector2d shift = -side / std::tan(sun.sun_elevation_rad) * Eigen::Vector2d(l.x(), l.y()).normalized();
  const PinholeCamera cam = testing::SmallRig().Camera();
  int shadowed_ok = 0, shadowed_n = 0, lit_ok = 0, lit_n = 0;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      if (view.semantic.at<uint8_t>(v, u) != static_cast<uint8_t>(terrain::SurfaceId::kGround)) continue;
      const double z = view.depth.at<float>(v, u);
      const Eigen::Vector2d p(-0.5 + z * (u - cam.cx) / cam.fx, -z * (v - cam.cy) / cam.fy);
      // Ground point q is shadowed iff q - s·shift/|shift|·... lies under the cube for some s in
      // [0, 1]: the cube's footprint swept along the shadow direction (a convex hexagon). Test it
      // by sampling, with a 3 cm margin each way so bilinear map edges do not count.
      auto in_shadow = [&](double margin) {
        for (double s = 0.0; s <= 1.0; s += 0.01) {
          const Eigen::Vector2d q = p - s * shift;
          if (std::abs(q.x()) < side / 2 + margin && std::abs(q.y()) < side / 2 + margin) return true;
        }
        return false;
      };
      const float L = view.image.at<float>(v, u);
      if (in_shadow(-0.03)) {
        ++shadowed_n;
        shadowed_ok += L == 0.0f;
      } else if (!in_shadow(0.03)) {
        ++lit_n;
        lit_ok += L > 0.0f;
      }
    }
  }
  ASSERT_GT(shadowed_n, 200) << "the shadow must be in view";
  EXPECT_EQ(shadowed_ok, shadowed_n) << "ground pixels inside the cast shadow must be dark";
  EXPECT_EQ(lit_ok, lit_n) << "ground pixels outside the cast shadow must be lit";
}

INSTANTIATE_TEST_SUITE_P(Modes, RockShadow, ::testing::Values(ShadowMode::kSunMap, ShadowMode::kRays),
                         [](const ::testing::TestParamInfo<ShadowMode>& info) {
                           return info.param == ShadowMode::kSunMap ? "SunMap" : "Rays";
                         });

}  // namespace
}  // namespace regolith::sim
