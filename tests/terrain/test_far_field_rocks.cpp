// Rocks on the far-field ring (issue 14): the tile's rock field goes on beyond its edge, on the
// ring's own surface, with the preset's size-frequency law and the smallest size growing with
// distance; and the height query they stand on is exact on the ring's triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "terrain/far_field.h"
#include "terrain/far_field_rocks.h"
#include "terrain/rocks.h"
#include "terrain/terrain.h"

namespace regolith::terrain {
namespace {

TerrainConfig SmallEtna(double band_m) {
  TerrainConfig c = MakePresetConfig(Preset::kEtna, 5, 8.0);
  c.resolution_m = 0.05;
  c.far_field.extent_m = 300.0;
  c.far_field.rock_band_m = band_m;
  return c;
}

TEST(MeshHeightQuery, IsExactOnTheRingsVerticesAndLinearInsideItsTriangles) {
  const Terrain t = Generate(SmallEtna(0.0));
  const Mesh& ring = t.far_field;
  const MeshHeightQuery q(ring, -40.0, -40.0, 40.0, 40.0, 1.0);
  int checked = 0;
  for (size_t i = 0; i < ring.triangles.size(); i += 7) {
    const auto& tri = ring.triangles[i];
    const Eigen::Vector3d a = ring.vertices[tri[0]].cast<double>(), b = ring.vertices[tri[1]].cast<double>(),
                          c = ring.vertices[tri[2]].cast<double>();
    if (std::max({std::abs(a.x()), std::abs(a.y()), std::abs(b.x()), std::abs(b.y())}) > 39.0) continue;
    const Eigen::Vector3d p = 0.2 * a + 0.3 * b + 0.5 * c;  // inside, away from the edges
    const std::optional<double> z = q.HeightAt(p.x(), p.y());
    ASSERT_TRUE(z.has_value()) << "no triangle under (" << p.x() << ", " << p.y() << ")";
    EXPECT_NEAR(*z, p.z(), 1e-5) << "triangle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 500);
  EXPECT_FALSE(q.HeightAt(0.0, 0.0).has_value()) << "the tile is the ring's hole";
  EXPECT_FALSE(q.HeightAt(45.0, 0.0).has_value()) << "beyond the query's rectangle";
}

TEST(FarFieldRocks, StandOnTheRingWithinTheBandAndAreNotSmallerThanTheirDistanceAllows) {
  const TerrainConfig c = SmallEtna(20.0);
  const Terrain t = Generate(c);
  const std::vector<RockInstance> ring_rocks =
      PlaceFarFieldRocks(c.rocks, c.far_field, t.height, t.far_field, t.rock_prototypes, c.seed);
  ASSERT_GT(ring_rocks.size(), 100u);
  const MeshHeightQuery q(t.far_field, -30.0, -30.0, 30.0, 30.0, 1.0);
  for (const RockInstance& r : ring_rocks) {
    const double x = r.center_world.x(), y = r.center_world.y(), beyond = t.height.DistanceBeyond(x, y);
    ASSERT_GT(beyond, 0.0);
    ASSERT_LT(beyond, 20.0);
    const double d_min = std::max(c.rocks.min_diameter_m, c.far_field.rock_min_diameter_per_m * std::exp2(std::floor(std::log2(std::max(beyond, 1.0)))));
    EXPECT_GE(r.diameter_m, d_min * (1.0 - 1e-6)) << "at " << beyond << " m beyond the edge";
    const std::optional<double> ground = q.HeightAt(x, y);
    ASSERT_TRUE(ground.has_value());
    EXPECT_NEAR(r.center_world.z(), *ground, 1e-6) << "the rock's centre is on the ring's surface";
    // Partly buried: the base is below the ring's surface, but not by more than its own height.
    const double base = r.T_world_rock.translation().z(), height = r.T_world_rock.linear().col(2).norm();
    EXPECT_LE(base, *ground + 1e-6);
    EXPECT_GT(base, *ground - height);
  }
}

TEST(FarFieldRocks, EachBandHasTheTilesDensityAboveItsSmallestSize) {
  // An 8 m tile and an 8 m band: bands [0, 1), [1, 2), [2, 4), [4, 8) m beyond the edge, of
  // 4·((4 + hi)² − (4 + lo)²) m², each with the tile's size law above max(min, 0.02·lo).
  TerrainConfig c = SmallEtna(8.0);
  c.far_field.rock_min_diameter_per_m = 0.02;
  const Terrain t = Generate(c);
  const double lo[] = {0.0, 1.0, 2.0, 4.0}, hi[] = {1.0, 2.0, 4.0, 8.0};
  double expected[4] = {0.0}, count[4] = {0.0};
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    for (const RockInstance& r :
         PlaceFarFieldRocks(c.rocks, c.far_field, t.height, t.far_field, t.rock_prototypes, seed)) {
      const double beyond = t.height.DistanceBeyond(r.center_world.x(), r.center_world.y());
      for (int b = 0; b < 4; ++b) count[b] += beyond >= lo[b] && beyond < hi[b];
    }
    for (int b = 0; b < 4; ++b) {
      const double area = 4.0 * ((4.0 + hi[b]) * (4.0 + hi[b]) - (4.0 + lo[b]) * (4.0 + lo[b]));
      expected[b] += ExpectedRockCount(c.rocks, area, std::max(c.rocks.min_diameter_m, 0.02 * lo[b]));
    }
  }
  for (int b = 0; b < 4; ++b) {
    ASSERT_GT(expected[b], 200.0);
    EXPECT_NEAR(count[b], expected[b], 4.0 * std::sqrt(expected[b])) << "band [" << lo[b] << ", " << hi[b] << ") m";
  }
}

TEST(FarFieldRocks, TheTilesOwnRocksStayAsTheyWereAndTheRingsComeAfter) {
  const Terrain without = Generate(SmallEtna(0.0)), with = Generate(SmallEtna(20.0));
  ASSERT_GT(with.rocks.size(), without.rocks.size());
  for (size_t i = 0; i < without.rocks.size(); ++i) {
    EXPECT_EQ(with.rocks[i].diameter_m, without.rocks[i].diameter_m);
    EXPECT_TRUE(with.rocks[i].T_world_rock.isApprox(without.rocks[i].T_world_rock, 0.0f)) << "rock " << i;
  }
  for (size_t i = without.rocks.size(); i < with.rocks.size(); ++i)
    EXPECT_GT(with.height.DistanceBeyond(with.rocks[i].center_world.x(), with.rocks[i].center_world.y()), 0.0);
  const Terrain again = Generate(SmallEtna(20.0));
  ASSERT_EQ(again.rocks.size(), with.rocks.size());
  EXPECT_TRUE(again.rocks.back().T_world_rock.isApprox(with.rocks.back().T_world_rock, 0.0f));
}

TEST(FarFieldRocks, NoneWithoutARingOrWithoutRocks) {
  TerrainConfig lab = MakePresetConfig(Preset::kLab, 5, 8.0);
  lab.resolution_m = 0.05;
  const Terrain t = Generate(lab);
  for (const RockInstance& r : t.rocks) EXPECT_LE(t.height.DistanceBeyond(r.center_world.x(), r.center_world.y()), 0.0);
  TerrainConfig bare = SmallEtna(20.0);
  bare.rocks.enabled = false;
  EXPECT_TRUE(Generate(bare).rocks.empty());
}

}  // namespace
}  // namespace regolith::terrain
