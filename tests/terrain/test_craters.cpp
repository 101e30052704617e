// Crater population statistics (cumulative SFD N(>D) = c·D^-b) and the fresh-crater profile.
#include <gtest/gtest.h>

#include <cmath>

#include "terrain/craters.h"

namespace regolith::terrain {
namespace {

CraterConfig LunarCraters() {
  CraterConfig c;
  c.enabled = true;
  c.sfd_c = std::pow(10.0, -1.1);
  c.sfd_b = 2.0;
  c.min_diameter_m = 0.3;
  c.max_diameter_m = 15.0;
  return c;
}

TEST(Craters, PopulationFollowsCumulativeSfd) {
  const CraterConfig config = LunarCraters();
  const double half = 60.0, area = 4 * half * half;  // 14400 m²: ~12700 craters above 0.3 m
  for (uint64_t seed : {1u, 2u, 3u}) {
    const auto craters = SampleCraters(config, -half, -half, half, half, seed);
    for (double d : {0.3, 0.6, 1.2, 2.4, 4.8}) {
      // Independent ground truth: the closed form of the truncated power law on this area.
      const double expected = area * config.sfd_c * (std::pow(d, -2.0) - std::pow(config.max_diameter_m, -2.0));
      int observed = 0;
      for (const auto& c : craters) observed += c.diameter_m >= d;
      EXPECT_NEAR(observed, expected, 4.0 * std::sqrt(expected) + 1.0)
          << "seed " << seed << ", N(>" << d << " m) on " << area << " m²";
    }
    for (const auto& c : craters) {
      ASSERT_GE(c.diameter_m, config.min_diameter_m);
      ASSERT_LE(c.diameter_m, config.max_diameter_m);
      ASSERT_TRUE(std::abs(c.center.x()) <= half && std::abs(c.center.y()) <= half) << "centre outside the area";
    }
  }
}

TEST(Craters, DisabledGivesNone) {
  CraterConfig config = LunarCraters();
  config.enabled = false;
  EXPECT_TRUE(SampleCraters(config, 0, 0, 10, 10, 1).empty());
}

TEST(Craters, ProfileDepthRimAndEjectaFalloff) {
  const double depth = 0.15, rim = 0.036;
  EXPECT_NEAR(CraterProfile(1.0, depth, rim), rim, 1e-12) << "rim crest at r = R";
  EXPECT_NEAR(CraterProfile(1.0, depth, rim) - CraterProfile(0.0, depth, rim), depth, 1e-12)
      << "depth measured from the rim crest to the floor";
  EXPECT_NEAR(CraterProfile(kEjectaExtentRadii, depth, rim), 0.0, 1e-12) << "ejecta ends continuously";
  EXPECT_EQ(CraterProfile(5.0, depth, rim), 0.0);
  // Outside the rim the blanket thins as (r/R)^-3 (minus the constant that ends it at 3R).
  const double tail = 1.0 / 27.0;
  for (double x : {1.2, 1.5, 2.0, 2.5}) {
    const double expected = rim * (std::pow(x, -3.0) - tail) / (1.0 - tail);
    EXPECT_NEAR(CraterProfile(x, depth, rim), expected, 1e-12) << "x = " << x;
  }
  for (double x = 0.0; x < 1.0; x += 0.05)
    EXPECT_LT(CraterProfile(x, depth, rim), CraterProfile(x + 0.05, depth, rim)) << "bowl rises to the rim, x = " << x;
}

TEST(Craters, StampedCraterHasItsDepthAndRim) {
  Heightfield h;
  h.nx = h.ny = 401;
  h.resolution_m = 0.01;
  h.origin_x_m = h.origin_y_m = -2.0;
  h.z.assign(401 * 401, 0.0f);
  CraterConfig config = LunarCraters();
  const double d = 1.6;  // ejecta reach 2.4 m < the 2.83 m to the corners
  ApplyCraters({Crater{Eigen::Vector2d(0.0, 0.0), d}}, config, &h);
  float lowest = 1e9f, highest = -1e9f;
  for (float z : h.z) {
    lowest = std::min(lowest, z);
    highest = std::max(highest, z);
  }
  EXPECT_NEAR(lowest, (config.rim_ratio - config.depth_ratio) * d, 1e-5) << "floor at the centre";
  EXPECT_NEAR(highest, config.rim_ratio * d, 1e-3 * d) << "rim crest (grid points within 1 cm of r = R)";
  EXPECT_NEAR(highest - lowest, config.depth_ratio * d, 1e-3 * d) << "depth/diameter";
  EXPECT_EQ(h.At(0, 0), 0.0f) << "beyond 3R the surface is untouched";
}

}  // namespace
}  // namespace regolith::terrain
