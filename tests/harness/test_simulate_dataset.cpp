// SimulateToDataset on a tiny scenario: re-running into the same folder works (the KITTI PNGs are
// hard links of the EuRoC ones) and leaves only the new run's frames, keeping the user's files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"

namespace regolith::scenarios {
namespace fs = std::filesystem;
namespace {

const char* kTiny = R"(name: tiny
seed: 5
terrain: {preset: etna, size_m: 6, resolution_m: 0.1, rocks: {enabled: false}}
rig: {width: 48, height: 32, fx: 40}
path:
  segments:
    - line: {to: [1, 0]}
)";

std::string TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("regolith_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

int CountFiles(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

int CountLines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

TEST(SimulateDataset, SecondRunIntoTheSameFolderReplacesTheFirst) {
  const Scenario s = ParseScenarioText(kTiny, "tiny.yaml");
  const std::string dir = TempDir("rerun");
  fs::create_directories(dir);
  { std::ofstream(dir + "/notes.txt") << "the user's own file\n"; }
  SimulateOptions options;
  options.compute_overlap = false;
  options.max_frames = 3;
  ASSERT_EQ(SimulateToDataset(s, dir, options).frames, 3);
  options.max_frames = 2;
  SimulateResult second;
  ASSERT_NO_THROW(second = SimulateToDataset(s, dir, options)) << "re-run into " << dir;
  EXPECT_EQ(second.frames, 2);
  for (const char* sub : {"mav0/cam0/data", "mav0/cam1/data", "kitti/image_0", "kitti/image_1", "depth"}) {
    EXPECT_EQ(CountFiles(fs::path(dir) / sub), 2) << sub << ": stale frames of the 3-frame run";
  }
  EXPECT_EQ(CountLines(fs::path(dir) / "kitti/times.txt"), 2);
  EXPECT_EQ(CountLines(fs::path(dir) / "timestamps.txt"), 2);
  EXPECT_TRUE(fs::exists(dir + "/notes.txt")) << "files that simulate did not write must stay";
  fs::remove_all(dir);
}

TEST(SimulateDataset, DistortedRigSkipsKittiWithANotice) {
  Scenario s = ParseScenarioText(kTiny, "tiny.yaml");
  s.rig.k1 = -0.05;  // KITTI's calib.txt cannot describe it
  const std::string dir = TempDir("distorted");
  SimulateOptions options;
  options.compute_overlap = false;
  options.write_depth = false;
  options.max_frames = 1;
  const SimulateResult r = SimulateToDataset(s, dir, options);
  EXPECT_FALSE(fs::exists(dir + "/kitti")) << "ideal P0/P1 next to distorted images would be wrong";
  ASSERT_EQ(r.notices.size(), 1u);
  EXPECT_NE(r.notices[0].find("distortion"), std::string::npos) << r.notices[0];
  std::ifstream cam0(dir + "/mav0/cam0/sensor.yaml");
  const std::string text((std::istreambuf_iterator<char>(cam0)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("(rectified)"), std::string::npos) << text;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regolith::scenarios
