// Rock population (Golombek & Rapp 1997 fractional area) and rock prototype shape.
#include <gtest/gtest.h>

#include <cmath>

#include "terrain/rocks.h"

namespace regolith::terrain {
namespace {

Heightfield FlatGround(double size, double resolution) {
  Heightfield h;
  h.nx = h.ny = static_cast<int>(std::lround(size / resolution)) + 1;
  h.resolution_m = resolution;
  h.origin_x_m = h.origin_y_m = -0.5 * size;
  h.z.assign(static_cast<size_t>(h.nx) * h.ny, 0.0f);
  return h;
}

// Independent ground truth: n(D) = k q e^{-qD} / (π D²/4) integrated with Simpson's rule in D,
// and its area-weighted moments.
struct Moments {
  double count = 0, area = 0, area_sq = 0;
};
Moments Integrate(double k, double q, double d0, double d1) {
  const int n = 200000;
  const double h = (d1 - d0) / n;
  Moments m;
  for (int i = 0; i <= n; ++i) {
    const double d = d0 + i * h, a = M_PI * d * d / 4.0;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double density = k * q * std::exp(-q * d) / a;
    m.count += w * density;
    m.area += w * density * a;
    m.area_sq += w * density * a * a;
  }
  m.count *= h / 3;
  m.area *= h / 3;
  m.area_sq *= h / 3;
  return m;
}

TEST(Rocks, GolombekQ) {
  EXPECT_NEAR(GolombekQ(0.05, false), 1.79 + 0.152 / 0.05, 1e-12);
  EXPECT_NEAR(GolombekQ(0.05, true), 0.5648 + 0.01285 / 0.05, 1e-12);
}

class RockPopulation : public ::testing::TestWithParam<bool> {};

TEST_P(RockPopulation, FollowsGolombekFractionalArea) {
  RockConfig config;
  config.k = 0.08;
  config.lunar_q = GetParam();
  config.min_diameter_m = 0.05;
  config.max_diameter_m = 1.5;
  config.prototypes = 1;
  const Heightfield ground = FlatGround(40.0, 0.5);
  const double area = ground.SizeX() * ground.SizeY();
  const std::vector<Mesh> prototypes = {MakeRockPrototype(config, 1, 0)};
  const auto rocks = PlaceRocks(config, ground, prototypes, 7);
  const double q = GolombekQ(config.k, config.lunar_q);
  for (double d : {0.05, 0.1, 0.2, 0.4}) {
    const Moments m = Integrate(config.k, q, d, config.max_diameter_m);
    int count = 0;
    double covered = 0.0;
    for (const auto& r : rocks) {
      if (r.diameter_m < d) continue;
      ++count;
      covered += M_PI * r.diameter_m * r.diameter_m / 4.0;
    }
    EXPECT_NEAR(count, m.count * area, 4.0 * std::sqrt(m.count * area) + 1.0) << "N(>" << d << " m)";
    // F(D) - F(Dmax) analytically; a compound-Poisson sum of areas has variance A·∫ n a² dD.
    const double f_expected = GolombekCumulativeArea(config, d) - GolombekCumulativeArea(config, config.max_diameter_m);
    EXPECT_NEAR(f_expected, m.area, 1e-6) << "Simpson check of F(D)";
    EXPECT_NEAR(covered / area, f_expected, 4.0 * std::sqrt(m.area_sq * area) / area)
        << "fractional area of rocks >= " << d << " m (lunar q: " << config.lunar_q << ")";
    EXPECT_NEAR(ExpectedRockCount(config, area, d), m.count * area, 1e-3 * m.count * area) << "sampler table";
  }
}

INSTANTIATE_TEST_SUITE_P(MarsAndMoon, RockPopulation, ::testing::Values(false, true));

TEST(Rocks, PrototypeIsUnitDiameterOnItsBaseAndClosed) {
  RockConfig config;
  for (int i = 0; i < 4; ++i) {
    const Mesh m = MakeRockPrototype(config, 3, i);
    Eigen::Vector3f lo = m.vertices[0], hi = m.vertices[0];
    for (const auto& v : m.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    EXPECT_NEAR(0.5 * ((hi - lo).x() + (hi - lo).y()), 1.0, 1e-5) << "prototype " << i << ": mean diameter";
    EXPECT_NEAR(lo.z(), 0.0, 1e-6) << "prototype " << i << ": base at z = 0";
    EXPECT_NEAR(lo.x() + hi.x(), 0.0, 1e-5) << "prototype " << i << ": centred in x";
    EXPECT_GT(hi.z(), 0.8 * config.flattening - 1e-5);
    EXPECT_LT(hi.z(), 1.2 * config.flattening + 1e-5) << "prototype " << i << ": flattened";
    // Outward (counter-clockwise) faces give a positive enclosed volume (divergence theorem).
    double volume = 0.0;
    for (const auto& t : m.triangles)
      volume += m.vertices[t[0]].cast<double>().dot(m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) / 6.0;
    EXPECT_GT(volume, 0.1 * config.flattening) << "prototype " << i << ": volume " << volume;
    EXPECT_EQ(m.triangles.size(), 20u * (1u << (2 * config.subdivisions)));
  }
}

TEST(Rocks, PartiallyBuriedAndOnTheGround) {
  RockConfig config;
  config.burial = 0.3;
  config.max_tilt_rad = 0.0;
  const Heightfield ground = FlatGround(10.0, 0.1);
  const std::vector<Mesh> prototypes = {MakeRockPrototype(config, 1, 0), MakeRockPrototype(config, 1, 1)};
  const auto rocks = PlaceRocks(config, ground, prototypes, 3);
  ASSERT_GT(rocks.size(), 20u);
  for (const auto& r : rocks) {
    float bottom = 1e9f, top = -1e9f;
    for (const auto& v : prototypes[r.prototype].vertices) {
      const float z = (r.T_world_rock * v).z();
      bottom = std::min(bottom, z);
      top = std::max(top, z);
    }
    EXPECT_NEAR(-bottom / (top - bottom), config.burial, 1e-4) << "buried fraction of a rock on flat ground";
    EXPECT_EQ(r.center_world.z(), 0.0);
    EXPECT_GE(r.albedo, 0.02f);
  }
}

TEST(Rocks, LargeRocksUseTheFinerPrototypeOfTheirShape) {
  RockConfig config;
  config.prototypes = 3;
  const std::vector<Mesh> prototypes = MakeRockPrototypes(config, 4);
  ASSERT_EQ(prototypes.size(), 6u);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(prototypes[i + 3].triangles.size(), 4 * prototypes[i].triangles.size()) << "shape " << i;
  const auto rocks = PlaceRocks(config, FlatGround(20.0, 0.2), prototypes, 5);
  int large = 0;
  for (const auto& r : rocks) {
    const bool detailed = r.diameter_m >= config.detailed_diameter_m;
    large += detailed;
    EXPECT_EQ(r.prototype >= 3, detailed) << "rock of " << r.diameter_m << " m uses prototype " << r.prototype;
  }
  EXPECT_GT(large, 0);
}

}  // namespace
}  // namespace regolith::terrain
