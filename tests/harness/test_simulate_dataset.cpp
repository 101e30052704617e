// SimulateToDataset on a tiny scenario: re-running into the same folder works (the KITTI PNGs are
// hard links of the EuRoC ones) and leaves only the new run's frames, keeping the user's files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "sim/export/depth_exr.h"
#include "sim/export/tum_rgbd_writer.h"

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

/// The lines of a TUM list without its '#' header lines.
std::vector<std::string> ListRows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  }
  return rows;
}

/// One row of tum_rgbd/associations.txt: "t rgb/<t>.png t depth/<t>.png".
struct Association {
  std::string t_rgb, rgb, t_depth, depth;
};

std::vector<Association> Associations(const std::string& dataset_dir) {
  std::vector<Association> rows;
  for (const std::string& line : ListRows(fs::path(dataset_dir) / "tum_rgbd/associations.txt")) {
    std::istringstream row(line);
    Association a;
    row >> a.t_rgb >> a.rgb >> a.t_depth >> a.depth;
    rows.push_back(a);
  }
  return rows;
}

/// The scenario for RGB-D exports: an image wide enough for SGM's 64 disparities.
Scenario RgbdScenario() {
  Scenario s = ParseScenarioText(kTiny, "tiny.yaml");
  s.rig.width = 160;
  s.rig.height = 120;
  s.rig.fx = 120;
  return s;
}

TEST(SimulateDataset, TumRgbdWithExactDepthReadsBackThroughOpenCvAsMetres) {
  const Scenario s = RgbdScenario();
  const std::string dir = TempDir("rgbd_exact");
  SimulateOptions options;
  options.compute_overlap = false;
  options.max_frames = 2;
  options.rgbd_depth = "exact";
  ASSERT_EQ(SimulateToDataset(s, dir, options).frames, 2);
  const fs::path rgbd = fs::path(dir) / "tum_rgbd";
  const std::vector<Association> assoc = Associations(dir);
  ASSERT_EQ(assoc.size(), 2u);
  EXPECT_EQ(ListRows(rgbd / "rgb.txt").size(), 2u);
  EXPECT_EQ(ListRows(rgbd / "depth.txt").size(), 2u);
  EXPECT_EQ(ListRows(rgbd / "groundtruth.txt").size(), 2u);
  const auto& [t_rgb, rgb, t_depth, depth] = assoc[1];
  EXPECT_EQ(t_rgb, t_depth);
  const cv::Mat grey = cv::imread((rgbd / rgb).string(), cv::IMREAD_UNCHANGED);
  const cv::Mat d16 = cv::imread((rgbd / depth).string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(grey.type(), CV_8UC1) << rgb;
  ASSERT_EQ(d16.type(), CV_16UC1) << depth << ": 16-bit depth";
  // The same frame's exact depth EXR (named by its integer nanoseconds).
  std::string ns_name = t_rgb;
  ns_name.erase(ns_name.find('.'), 1);
  const cv::Mat exact = sim::ReadDepthExr(dir + "/depth/" + std::to_string(std::stoll(ns_name)) + ".exr");
  ASSERT_EQ(exact.size(), d16.size());
  int compared = 0;
  for (int v = 0; v < exact.rows; ++v) {
    for (int u = 0; u < exact.cols; ++u) {
      const float z = exact.at<float>(v, u);
      const uint16_t raw = d16.at<uint16_t>(v, u);
      if (z <= 0.0f || z > 13.0f) continue;
      EXPECT_NEAR(raw / sim::kTumDepthPerMetre, z, 0.5 / sim::kTumDepthPerMetre) << "(" << u << ", " << v << ")";
      ++compared;
    }
  }
  EXPECT_GT(compared, exact.rows * exact.cols / 4) << "the ground within 13 m (the rest is sky)";
  EXPECT_TRUE(fs::exists(rgbd / "orbslam2_rgbd.yaml"));
  fs::remove_all(dir);
}

TEST(SimulateDataset, TumRgbdWithSgmDepthIsCloseToTheExactDepth) {
  const Scenario s = RgbdScenario();
  const std::string dir = TempDir("rgbd_sgm");
  SimulateOptions options;
  options.compute_overlap = false;
  options.max_frames = 1;
  options.rgbd_depth = "sgm";
  ASSERT_EQ(SimulateToDataset(s, dir, options).frames, 1);
  const std::vector<Association> assoc = Associations(dir);
  ASSERT_EQ(assoc.size(), 1u);
  const cv::Mat d16 = cv::imread(dir + "/tum_rgbd/" + assoc[0].depth, cv::IMREAD_UNCHANGED);
  const cv::Mat exact = sim::ReadDepthExr(dir + "/depth/" + std::to_string(s.start_epoch_ns) + ".exr");
  ASSERT_EQ(d16.type(), CV_16UC1);
  int near = 0, valid = 0, equal = 0;
  std::vector<double> relative_error;
  for (int v = 0; v < exact.rows; ++v) {
    for (int u = 0; u < exact.cols; ++u) {
      const float z = exact.at<float>(v, u);
      if (z <= 0.0f || z > 4.0f) continue;
      ++near;
      const double sgm = d16.at<uint16_t>(v, u) / sim::kTumDepthPerMetre;
      if (sgm <= 0.0) continue;
      ++valid;
      relative_error.push_back(std::abs(sgm - z) / z);
      equal += std::abs(sgm - z) < 0.5 / sim::kTumDepthPerMetre ? 1 : 0;
    }
  }
  ASSERT_GT(near, 1000);
  ASSERT_FALSE(relative_error.empty());
  std::nth_element(relative_error.begin(), relative_error.begin() + relative_error.size() / 2, relative_error.end());
  const double median = relative_error[relative_error.size() / 2];
  std::printf("[ measured ] SGM depth within 4 m (160x120 px): %d of %d valid, median relative error %.4f, "
              "%d equal to the exact depth\n", valid, near, median, equal);
  EXPECT_GT(valid, near * 4 / 10) << "SGM matches much of the near ground";
  EXPECT_LT(median, 0.05) << "and is close to the truth there";
  EXPECT_LT(equal, valid / 2) << "it is stereo depth, not the renderer's";
  fs::remove_all(dir);
}

TEST(SimulateDataset, TumRgbdOfADistortedRigIsRefusedWithTheReason) {
  Scenario s = RgbdScenario();
  s.rig.k1 = -0.05;
  SimulateOptions options;
  options.compute_overlap = false;
  options.max_frames = 1;
  options.rgbd_depth = "exact";
  try {
    SimulateToDataset(s, TempDir("rgbd_distorted"), options);
    FAIL() << "a distorted rig has no TUM RGB-D description";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("distortion"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace regolith::scenarios
