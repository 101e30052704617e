// The far-field ring (issue 14): it starts on the tile's border, vertex for vertex, covers the
// square out to its extent exactly once with up-facing triangles (no crack, no fold), continues
// the tile's relief, grows its hills in away from the tile, and drops with the planet's curvature.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "terrain/craters.h"
#include "terrain/far_field.h"
#include "terrain/terrain.h"

namespace regolith::terrain {
namespace {

/// A 6 m tile at 0.1 m of height sin(x)·cos(y)/5, centred on the origin.
Heightfield WavyTile() {
  Heightfield h;
  h.nx = h.ny = 61;
  h.resolution_m = 0.1;
  h.origin_x_m = h.origin_y_m = -3.0;
  h.z.resize(61 * 61);
  for (int iy = 0; iy < h.ny; ++iy)
    for (int ix = 0; ix < h.nx; ++ix)
      h.At(ix, iy) = static_cast<float>(0.2 * std::sin(h.origin_x_m + ix * 0.1) * std::cos(h.origin_y_m + iy * 0.1));
  return h;
}

FbmRelief NoRelief() {
  FbmRelief f;
  f.scale_m = 0.0f;
  f.wavelength_m = 10.0f;
  f.grid_octaves = 5;
  return f;
}

FarFieldConfig Ring(double extent_m, double hills_m, double radius_m) {
  FarFieldConfig c;
  c.enabled = true;
  c.extent_m = extent_m;
  c.hill_relief_m = hills_m;
  c.planet_radius_m = radius_m;
  return c;
}

/// Chebyshev distance beyond the 6 m tile [m].
double BeyondTile(const Eigen::Vector3f& p) { return std::max(std::abs(p.x()), std::abs(p.y())) - 3.0; }

TEST(FarField, StartsOnTheTileBorderVertexForVertexAndEveryTriangleFacesUp) {
  const Heightfield tile = WavyTile();
  const Mesh ring = MakeFarField(tile, NoRelief(), Ring(200.0, 2.0, 0.0), 7);
  ASSERT_GT(ring.triangles.size(), 1000u);
  const int n = tile.nx - 1;
  // Loop 0 runs counter-clockwise from (x0, y0): bottom, right, top, left.
  for (int j = 0; j < 4 * n; ++j) {
    const int i = j % n, side = j / n;
    const int ix = side == 0 ? i : side == 1 ? n : side == 2 ? n - i : 0;
    const int iy = side == 0 ? 0 : side == 1 ? i : side == 2 ? n : n - i;
    const Eigen::Vector3f expected(static_cast<float>(tile.origin_x_m + ix * tile.resolution_m),
                                   static_cast<float>(tile.origin_y_m + iy * tile.resolution_m), tile.At(ix, iy));
    ASSERT_EQ(ring.vertices[j], expected) << "border vertex " << j;
  }
  for (size_t t = 0; t < ring.triangles.size(); ++t) {
    const Eigen::Vector3i& f = ring.triangles[t];
    const Eigen::Vector3f a = ring.vertices[f[0]], b = ring.vertices[f[1]], c = ring.vertices[f[2]];
    const float up = (b - a).cross(c - a).z();
    ASSERT_GT(up, 0.0f) << "triangle " << t << " faces down or is degenerate";
  }
}

TEST(FarField, CoversTheSquareOutToItsExtentOnceAndSharesOnlyTheTilesBorderEdges) {
  const Heightfield tile = WavyTile();
  const double extent = 200.0;
  const Mesh ring = MakeFarField(tile, NoRelief(), Ring(extent, 2.0, 0.0), 7);
  // Projected area: all triangles face up, so overlaps would add and holes would subtract.
  double area = 0.0;
  for (const Eigen::Vector3i& f : ring.triangles) {
    const Eigen::Vector2d a = ring.vertices[f[0]].head<2>().cast<double>(), b = ring.vertices[f[1]].head<2>().cast<double>(),
                          c = ring.vertices[f[2]].head<2>().cast<double>();
    area += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  EXPECT_NEAR(area, 4.0 * extent * extent - 36.0, 1e-5 * 4.0 * extent * extent);
  // Edges used once form the boundary: exactly the tile's border and the outer square.
  std::map<std::pair<int, int>, int> uses;
  for (const Eigen::Vector3i& f : ring.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(f[k], f[(k + 1) % 3])];
  int tile_edges = 0, outer_edges = 0;
  for (const auto& [edge, count] : uses) {
    ASSERT_LE(count, 2) << "edge " << edge.first << "-" << edge.second << " is shared by " << count << " triangles";
    if (count == 2) continue;
    const Eigen::Vector3f a = ring.vertices[edge.first], b = ring.vertices[edge.second];
    if (BeyondTile(a) < 1e-5 && BeyondTile(b) < 1e-5) {
      ++tile_edges;
      EXPECT_NEAR((a - b).head<2>().norm(), tile.resolution_m, 1e-5) << "a border edge spans more than one cell";
    } else {
      ASSERT_NEAR(BeyondTile(a), extent - 3.0, 1e-3) << "open edge inside the ring at " << a.transpose();
      ASSERT_NEAR(BeyondTile(b), extent - 3.0, 1e-3) << "open edge inside the ring at " << b.transpose();
      ++outer_edges;
    }
  }
  EXPECT_EQ(tile_edges, 4 * (tile.nx - 1));
  EXPECT_GT(outer_edges, 100);
}

TEST(FarField, HillsGrowInAwayFromTheTileAndTheSurfaceDropsWithCurvature) {
  Heightfield flat = WavyTile();
  std::fill(flat.z.begin(), flat.z.end(), 0.0f);
  const double hills = 10.0;
  const FarFieldConfig hilly = Ring(3000.0, hills, 0.0);
  const Mesh ring = MakeFarField(flat, NoRelief(), hilly, 7);
  double sum = 0.0, sum2 = 0.0;
  int far = 0;
  for (const Eigen::Vector3f& p : ring.vertices) {
    const double d = BeyondTile(p);
    if (d < 0.5) {
      EXPECT_LT(std::abs(p.z()), 0.05) << "at " << p.transpose() << ": the hills must fade to the tile";
    }
    if (d < 400.0) continue;  // nearer loops lie within a hill wavelength of each other
    sum += p.z();
    sum2 += p.z() * p.z();
    ++far;
  }
  ASSERT_GT(far, 1000);
  const double sd = std::sqrt(sum2 / far - (sum / far) * (sum / far));
  EXPECT_GT(sd, 0.5 * hills);
  EXPECT_LT(sd, 1.5 * hills);

  const double radius = 1.7374e6;  // the Moon
  const Mesh curved = MakeFarField(flat, NoRelief(), Ring(3000.0, 0.0, radius), 7);
  for (const Eigen::Vector3f& p : curved.vertices) {
    if (BeyondTile(p) <= 0.0) continue;  // the tile's own loop is the tile's height
    const double r2 = static_cast<double>(p.x()) * p.x() + static_cast<double>(p.y()) * p.y();
    ASSERT_NEAR(p.z(), -r2 / (2.0 * radius), 1e-4 + 1e-6 * r2 / (2.0 * radius)) << "at " << p.transpose();
  }
}

TEST(FarField, ContinuesTheTilesOwnRelief) {
  TerrainConfig c = MakePresetConfig(Preset::kEtna, 5, 8.0);
  c.resolution_m = 0.05;
  c.rocks.enabled = false;
  c.far_field.hill_relief_m = 0.0;
  c.far_field.planet_radius_m = 0.0;
  c.far_field.extent_m = 40.0;
  const Terrain t = Generate(c);
  ASSERT_FALSE(t.far_field.vertices.empty());
  // The first loop beyond the border (about 0.1 m out) against the tile's border heights.
  const int border = 4 * (t.height.nx - 1);
  double max_step = 0.0, sum_step = 0.0;
  int near = 0;
  for (size_t v = border; v < t.far_field.vertices.size(); ++v) {
    const Eigen::Vector3f& p = t.far_field.vertices[v];
    const double d = std::max(std::abs(p.x()), std::abs(p.y())) - 4.0;
    if (d > 0.2) continue;
    ++near;
    const double step = std::abs(p.z() - t.GroundHeight(p.x(), p.y()));  // the nearest border height
    max_step = std::max(max_step, step);
    sum_step += step;
  }
  ASSERT_GT(near, 50);
  // What differs: about 0.1 m of slope and the octaves finer than the ring's cells.
  EXPECT_LT(max_step, 0.4 * c.relief_m) << "the ring must continue the tile's fBm, not start a new one";
  EXPECT_LT(sum_step / near, 0.1 * c.relief_m) << "the ring must continue the tile's fBm, not start a new one";
}

TEST(FarField, ATileCraterAcrossTheEdgeGoesOnIntoTheRing) {
  Heightfield tile = WavyTile();
  std::fill(tile.z.begin(), tile.z.end(), 0.0f);
  CraterConfig config;
  config.enabled = true;
  config.min_diameter_m = 0.1;
  config.max_diameter_m = 0.2;  // the ring's own population is below its resolution: only this one
  Crater crater;
  crater.center = Eigen::Vector2d(3.0, 0.5);  // on the tile's east edge
  crater.diameter_m = 2.0;
  crater.freshness = 0.6;
  ApplyCraters({crater}, config, &tile);
  const FarFieldConfig ring_config = Ring(100.0, 0.0, 0.0);
  Mesh ring = MakeFarField(tile, NoRelief(), ring_config, 7);
  ApplyCratersToFarField({crater}, config, tile, ring_config.growth, 7, &ring);
  double deepest = 0.0;
  int inside = 0;
  for (size_t v = 4 * (tile.nx - 1); v < ring.vertices.size(); ++v) {
    const Eigen::Vector3f& p = ring.vertices[v];
    const double x = (p.head<2>().cast<double>() - crater.center).norm() / 1.0;
    const double expected = x < kEjectaExtentRadii ? 0.6 * 2.0 * CraterProfile(x, config.depth_ratio, config.rim_ratio) : 0.0;
    ASSERT_NEAR(p.z(), expected, 1e-5) << "ring vertex at " << p.transpose();
    deepest = std::min(deepest, static_cast<double>(p.z()));
    inside += x < 1.0;
  }
  EXPECT_GT(inside, 5);
  EXPECT_LT(deepest, -0.1) << "the crater's bowl must reach the ring";
}

TEST(FarField, TheLunarRingHasCratersOfItsOwn) {
  TerrainConfig c = MakePresetConfig(Preset::kLunar, 9, 10.0);
  c.resolution_m = 0.05;
  c.rocks.enabled = false;
  c.relief_m = 0.0;  // the craters alone
  c.far_field.hill_relief_m = 0.0;
  c.far_field.planet_radius_m = 0.0;
  c.far_field.extent_m = 400.0;
  const Terrain t = Generate(c);
  double deepest = 0.0;
  for (const Eigen::Vector3f& p : t.far_field.vertices)
    if (BeyondTile(p) > 30.0) deepest = std::min(deepest, static_cast<double>(p.z()));  // beyond any tile ejecta
  EXPECT_LT(deepest, -0.1) << "the ring beyond the tile must have craters of its own";
}

TEST(FarField, AnExtentInsideTheTileIsRefusedNamingTheField) {
  TerrainConfig c = MakePresetConfig(Preset::kMars, 1, 20.0);
  c.far_field.extent_m = 9.0;
  std::string why;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("far_field.extent_m: 9"), std::string::npos) << why;
  c.far_field.growth = 2.0;
  c.far_field.extent_m = 100.0;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("far_field.growth"), std::string::npos) << why;
}

TEST(FarField, TheLabHasWallsAndNoRingTheOpenSitesHaveOne) {
  for (const Preset p : {Preset::kLab, Preset::kEtna, Preset::kLunar, Preset::kMars}) {
    TerrainConfig c = MakePresetConfig(p, 3, 6.0);
    c.resolution_m = 0.1;
    const Terrain t = Generate(c);
    EXPECT_EQ(t.far_field.triangles.empty(), p == Preset::kLab) << PresetName(p);
  }
}

}  // namespace
}  // namespace regolith::terrain
