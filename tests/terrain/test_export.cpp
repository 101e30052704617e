// PLY / EXR / CSV writers: sizes, headers, round trips and errors naming the path.
#include <gtest/gtest.h>

#include <map>

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include "terrain/export.h"

namespace regolith::terrain {
namespace {

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("regolith_terrain_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

Terrain SmallTerrain() {
  TerrainConfig c = MakePresetConfig(Preset::kLab, 2, 4.0);
  c.resolution_m = 0.1;
  return Generate(c);
}

TEST(Export, WorldMeshHoldsTerrainRocksAndWalls) {
  const Terrain t = SmallTerrain();
  const Mesh m = WorldMesh(t);
  size_t triangles = 2 * 40 * 40 + t.walls.triangles.size();
  for (const auto& r : t.rocks) triangles += t.rock_prototypes[r.prototype].triangles.size();
  EXPECT_EQ(m.triangles.size(), triangles);
  for (const auto& tri : m.triangles)
    for (int k = 0; k < 3; ++k) ASSERT_LT(static_cast<size_t>(tri[k]), m.vertices.size());
}

TEST(Export, PlyHeaderAndBinarySize) {
  Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5f}};
  m.triangles = {{0, 1, 2}};
  const std::string path = (TempDir("ply") / "tri.ply").string();
  WritePly(m, path);
  std::ifstream in(path, std::ios::binary);
  std::string line, header;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos) << header;
  EXPECT_NE(header.find("element vertex 3"), std::string::npos) << header;
  EXPECT_NE(header.find("element face 1"), std::string::npos) << header;
  const auto body = static_cast<size_t>(in.tellg());
  EXPECT_EQ(std::filesystem::file_size(path), body + 3 * 12 + 13);
  float v[9];
  in.read(reinterpret_cast<char*>(v), sizeof(v));
  EXPECT_EQ(v[8], 0.5f);
  unsigned char count = 0;
  int indices[3];
  in.read(reinterpret_cast<char*>(&count), 1);
  in.read(reinterpret_cast<char*>(indices), sizeof(indices));
  EXPECT_EQ(count, 3);
  EXPECT_EQ(indices[2], 2);
}

TEST(Export, ExrRoundTripNorthUp) {
  const Terrain t = SmallTerrain();
  const std::string dir = TempDir("exr").string();
  WriteExr(HeightImage(t.height), dir + "/height.exr");
  const FloatImage back = ReadExr(dir + "/height.exr");
  ASSERT_EQ(back.width, t.height.nx);
  ASSERT_EQ(back.height, t.height.ny);
  EXPECT_EQ(back.pixels[0], t.height.At(0, t.height.ny - 1)) << "row 0 is north (largest y)";
  EXPECT_EQ(back.pixels[static_cast<size_t>(t.height.ny - 1) * t.height.nx + 3], t.height.At(3, 0));
  const FloatImage albedo = AlbedoImage(t);
  WriteExr(albedo, dir + "/albedo.exr");
  EXPECT_EQ(ReadExr(dir + "/albedo.exr").pixels, albedo.pixels);
  const float x = static_cast<float>(t.height.origin_x_m + 5 * t.height.resolution_m);
  const float y = static_cast<float>(t.height.origin_y_m + (t.height.ny - 1) * t.height.resolution_m);
  EXPECT_EQ(albedo.pixels[5], t.albedo.At(Eigen::Vector3f(x, y, t.height.At(5, t.height.ny - 1))));
}

TEST(Export, GridsCarryTheirGeoreferenceInTheExrHeaderAndTerrainYaml) {
  const Terrain t = SmallTerrain();
  const std::string dir = TempDir("georef").string();
  WriteExr(HeightImage(t.height), dir + "/height.exr");
  const FloatImage back = ReadExr(dir + "/height.exr");
  ASSERT_GT(back.georef.spacing_m, 0.0) << "the header carries the georeference";
  EXPECT_EQ(back.georef.spacing_m, t.height.resolution_m);
  // Every pixel's value is the heightfield at the world point the georeference names.
  for (const auto& [col, row] : {std::pair{0, 0}, {3, 1}, {back.width - 1, back.height - 1}, {7, back.height / 2}}) {
    const double x = back.georef.x0_m + col * back.georef.spacing_m;
    const double y = back.georef.y0_m - row * back.georef.spacing_m;
    EXPECT_NEAR(back.pixels[static_cast<size_t>(row) * back.width + col], t.height.HeightAt(x, y), 1e-5)
        << "pixel (" << col << ", " << row << ") at world (" << x << ", " << y << ")";
  }
  EXPECT_NEAR(back.georef.x0_m, -t.config.size_m / 2, 1e-9) << "column 0 is the west edge";
  EXPECT_NEAR(back.georef.y0_m, t.config.size_m / 2, 1e-9) << "row 0 is the north edge";
  WriteTerrainYaml(t, dir + "/terrain.yaml");
  std::ifstream in(dir + "/terrain.yaml");
  std::map<std::string, std::string> keys;
  for (std::string line; std::getline(in, line);) {
    const size_t colon = line.find(':');
    if (line.empty() || line[0] == '#' || colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    value = value.substr(value.find_first_not_of(' '));
    keys[line.substr(0, colon)] = value.substr(0, value.find(' '));
  }
  EXPECT_EQ(std::stod(keys["x0_m"]), back.georef.x0_m);
  EXPECT_EQ(std::stod(keys["y0_m"]), back.georef.y0_m);
  EXPECT_EQ(std::stod(keys["spacing_m"]), back.georef.spacing_m);
  EXPECT_EQ(std::stoi(keys["width"]), back.width);
  EXPECT_EQ(std::stoi(keys["height"]), back.height);
  EXPECT_EQ(keys["preset"], PresetName(t.config.preset));
}

TEST(Export, RocksCsv) {
  const Terrain t = SmallTerrain();
  ASSERT_FALSE(t.rocks.empty());
  const std::string path = (TempDir("csv") / "rocks.csv").string();
  WriteRocksCsv(t.rocks, path);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,z,diameter");
  size_t rows = 0;
  double x, y, z, d;
  char comma;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    ASSERT_TRUE(row >> x >> comma >> y >> comma >> z >> comma >> d) << line;
    EXPECT_NEAR(d, t.rocks[rows].diameter_m, 1e-5);
    ++rows;
  }
  EXPECT_EQ(rows, t.rocks.size());
}

TEST(Export, UnwritablePathIsNamed) {
  const std::string bad = "/nonexistent_regolith_dir/sub/out";
  const Mesh m;
  for (const auto& write : std::vector<std::function<void()>>{
           [&] { WritePly(m, bad + ".ply"); },
           [&] { WriteExr(FloatImage{1, 1, {0.0f}, {}}, bad + ".exr"); },
           [&] { WriteRocksCsv({}, bad + ".csv"); }}) {
    try {
      write();
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ReadExr(bad + ".exr"), std::runtime_error);
}

}  // namespace
}  // namespace regolith::terrain
