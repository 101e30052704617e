// Generate(): determinism, config validation, presets, heightfield interpolation, mesh and walls.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "terrain/terrain.h"

namespace regolith::terrain {
namespace {

TerrainConfig SmallConfig(Preset preset, uint64_t seed = 5) {
  TerrainConfig c = MakePresetConfig(preset, seed, 8.0);
  c.resolution_m = 0.05;
  return c;
}

std::string ErrorOf(const TerrainConfig& config) {
  try {
    Generate(config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Terrain, SameSeedGivesIdenticalTerrain) {
  for (Preset preset : {Preset::kLab, Preset::kEtna, Preset::kLunar, Preset::kMars}) {
    const Terrain a = Generate(SmallConfig(preset)), b = Generate(SmallConfig(preset));
    EXPECT_EQ(a.height.z, b.height.z) << PresetName(preset) << ": heights differ between runs";
    ASSERT_EQ(a.rocks.size(), b.rocks.size()) << PresetName(preset);
    for (size_t i = 0; i < a.rocks.size(); ++i)
      ASSERT_TRUE(a.rocks[i].T_world_rock.matrix() == b.rocks[i].T_world_rock.matrix()) << "rock " << i;
    const Eigen::Vector3f p(0.123f, -1.7f, 0.0f);
    EXPECT_EQ(a.albedo.At(p), b.albedo.At(p));
    const Terrain c = Generate(SmallConfig(preset, 6));
    EXPECT_NE(a.height.z, c.height.z) << PresetName(preset) << ": another seed must give another terrain";
  }
}

TEST(Terrain, InvalidConfigNamesFieldAndValue) {
  TerrainConfig c = SmallConfig(Preset::kEtna);
  c.size_m = -3;
  EXPECT_EQ(ErrorOf(c), "terrain.size_m: -3 must be > 0");
  c = SmallConfig(Preset::kEtna);
  c.resolution_m = 0.0;
  EXPECT_EQ(ErrorOf(c), "terrain.resolution_m: 0 must be > 0");
  c = SmallConfig(Preset::kEtna);
  c.rocks.k = 1.5;
  EXPECT_EQ(ErrorOf(c), "terrain.rocks.k: 1.5 must be in (0, 1)");
  c = SmallConfig(Preset::kLunar);
  c.craters.max_diameter_m = 0.1;
  EXPECT_NE(ErrorOf(c).find("terrain.craters.max_diameter_m: 0.1"), std::string::npos) << ErrorOf(c);
  c = SmallConfig(Preset::kEtna);
  c.albedo.mean = 2.0;
  EXPECT_EQ(ErrorOf(c), "terrain.albedo.mean: 2 must be in (0, 1]");
  std::string why = "stale";
  EXPECT_TRUE(SmallConfig(Preset::kMars).IsValid(&why));
  EXPECT_EQ(why, "");
}

TEST(Terrain, ParsePresetListsAllowedValues) {
  EXPECT_EQ(ParsePreset("lunar"), Preset::kLunar);
  for (Preset p : {Preset::kLab, Preset::kEtna, Preset::kLunar, Preset::kMars}) EXPECT_EQ(ParsePreset(PresetName(p)), p);
  try {
    ParsePreset("moon");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'moon'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lab, etna, lunar, mars"), std::string::npos) << e.what();
  }
}

TEST(Terrain, PresetsHaveTheirLook) {
  const Terrain lunar = Generate(SmallConfig(Preset::kLunar));
  EXPECT_FALSE(lunar.craters.empty()) << "lunar has craters";
  EXPECT_EQ(lunar.config.sky_ambient, 0.0) << "no sky light on the Moon";
  EXPECT_TRUE(lunar.config.rocks.lunar_q);
  const Terrain etna = Generate(SmallConfig(Preset::kEtna));
  EXPECT_TRUE(etna.craters.empty());
  EXPECT_LE(etna.config.albedo.mean, 0.12) << "dark basalt";
  EXPECT_FALSE(etna.rocks.empty());
  const Terrain lab = Generate(SmallConfig(Preset::kLab));
  EXPECT_EQ(lab.walls.triangles.size(), 8u) << "four wall quads";
  float lo = 1e9f, hi = -1e9f;
  for (float z : lab.height.z) lo = std::min(lo, z), hi = std::max(hi, z);
  EXPECT_LT(hi - lo, 0.1f) << "flat lab floor";
  // Walls face the inside: their normals point toward the centre of the area.
  for (const auto& t : lab.walls.triangles) {
    const Eigen::Vector3f a = lab.walls.vertices[t[0]], b = lab.walls.vertices[t[1]], c = lab.walls.vertices[t[2]];
    const Eigen::Vector3f n = (b - a).cross(c - a), centroid = (a + b + c) / 3.0f;
    EXPECT_LT(n.dot(Eigen::Vector3f(centroid.x(), centroid.y(), 0.0f)), 0.0f) << "wall triangle faces outward";
  }
}

TEST(Terrain, GridCoversTheAreaCentredOnTheOrigin) {
  const Terrain t = Generate(SmallConfig(Preset::kMars));
  EXPECT_EQ(t.height.nx, 161);
  EXPECT_NEAR(t.height.origin_x_m, -4.0, 1e-12);
  EXPECT_NEAR(t.height.SizeX(), 8.0, 1e-9);
  double sum = 0.0, sum2 = 0.0;
  for (float z : t.height.z) sum += z, sum2 += double(z) * z;
  const double n = static_cast<double>(t.height.z.size());
  EXPECT_GT(std::sqrt(sum2 / n - sum * sum / (n * n)), 0.02) << "mars has relief";
}

TEST(Heightfield, HeightAtIsExactOnAPlane) {
  Heightfield h;
  h.nx = 11;
  h.ny = 7;
  h.resolution_m = 0.25;
  h.origin_x_m = -1.0;
  h.origin_y_m = 2.0;
  h.z.resize(77);
  const auto plane = [](double x, double y) { return 0.3 * x - 0.2 * y + 1.5; };
  for (int iy = 0; iy < h.ny; ++iy)
    for (int ix = 0; ix < h.nx; ++ix) h.At(ix, iy) = static_cast<float>(plane(-1.0 + 0.25 * ix, 2.0 + 0.25 * iy));
  for (double x = -1.0; x <= 1.5; x += 0.0731)
    for (double y = 2.0; y <= 3.5; y += 0.0617) {
      EXPECT_NEAR(h.HeightAt(x, y), plane(x, y), 1e-6) << "at " << x << ", " << y;
      EXPECT_TRUE(h.Contains(x, y));
    }
  const Eigen::Vector3d n = h.NormalAt(0.3, 2.7), expected = Eigen::Vector3d(-0.3, 0.2, 1.0).normalized();
  EXPECT_NEAR((n - expected).norm(), 0.0, 1e-6);
  EXPECT_FALSE(h.Contains(-1.1, 2.5));
}

TEST(Heightfield, DistanceBeyondIsTheChebyshevDistanceOutsideTheGrid) {
  Heightfield h;  // x in [-1, 3], y in [2, 4]: not square, so the two halves must not be mixed up
  h.nx = 41, h.ny = 21, h.resolution_m = 0.1, h.origin_x_m = -1.0, h.origin_y_m = 2.0;
  EXPECT_NEAR(h.DistanceBeyond(1.0, 3.0), -1.0, 1e-12);  // the centre: 1 m from the nearer (y) edges
  EXPECT_NEAR(h.DistanceBeyond(3.0, 3.0), 0.0, 1e-12);   // on the east edge
  EXPECT_NEAR(h.DistanceBeyond(3.5, 3.0), 0.5, 1e-12);
  EXPECT_NEAR(h.DistanceBeyond(-1.2, 4.7), 0.7, 1e-12);  // beyond a corner: the larger of the two
  EXPECT_NEAR(h.DistanceBeyond(2.9, 2.5), -0.1, 1e-12);
}

TEST(Heightfield, MeshHasTwoUpwardTrianglesPerCell) {
  const Terrain t = Generate(SmallConfig(Preset::kEtna));
  const Mesh m = HeightfieldMesh(t.height);
  ASSERT_EQ(m.vertices.size(), t.height.z.size());
  ASSERT_EQ(m.triangles.size(), 2u * 160u * 160u);
  for (size_t i = 0; i < m.triangles.size(); i += 997) {
    const auto& tri = m.triangles[i];
    const Eigen::Vector3f n = (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]);
    EXPECT_GT(n.z(), 0.0f) << "triangle " << i << " faces down";
  }
  EXPECT_EQ(m.vertices[5 * 161 + 7].z(), t.height.At(7, 5));
}

}  // namespace
}  // namespace regolith::terrain
