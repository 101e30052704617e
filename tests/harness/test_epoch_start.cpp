// Issue 12: a simulated sequence starts at a realistic Unix epoch (scenario key start_epoch_ns),
// the same in every output: EuRoC file names and CSVs, timestamps.txt, groundtruth.tum, KITTI
// times.txt and depth names; seconds are exact at that scale, and the EuRoC reader reads it back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "slam/io/euroc_reader.h"
#include "slam/io/output_writers.h"
#include "slam/io/time_stamp.h"

namespace regolith::scenarios {
namespace {

const char* kTiny = R"(name: tiny_epoch
seed: 5
start_epoch_ns: 1403636579763555584
terrain: {preset: etna, size_m: 6, resolution_m: 0.1, rocks: {enabled: false}}
rig: {width: 48, height: 32, fx: 40, rate_hz: 7.5}
imu: {rate_hz: 100}
path:
  segments:
    - line: {to: [1, 0]}
)";

std::string FirstLineOf(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {}
  return line;
}

TEST(EpochStart, EveryOutputCarriesTheSameEpochStamps) {
  const Scenario s = ParseScenarioText(kTiny, "tiny_epoch.yaml");
  const int64_t epoch = 1403636579763555584;
  ASSERT_EQ(s.start_epoch_ns, epoch);
  const auto dir = std::filesystem::temp_directory_path() / ("regolith_epoch_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  SimulateOptions options;
  options.max_frames = 3;
  SimulateToDataset(s, dir.string(), options);

  const auto dataset = slam::io::EurocDataset::Open(dir.string());
  ASSERT_EQ(dataset.size(), 3u);
  EXPECT_EQ(dataset.frame_time_ns(0), epoch) << "the first frame is at the epoch";
  EXPECT_EQ(dataset.frame_time_ns(1), epoch + FrameTimeNs(s, 1)) << "then epoch + sequence time (7.5 Hz)";
  EXPECT_TRUE(std::filesystem::exists(dir / "mav0/cam0/data" / (std::to_string(epoch) + ".png")));
  EXPECT_TRUE(std::filesystem::exists(dir / "depth" / (std::to_string(epoch) + ".exr")));
  ASSERT_FALSE(dataset.imu().empty());
  EXPECT_EQ(dataset.imu().front().t_ns, epoch) << "IMU starts with the first frame";
  ASSERT_TRUE(dataset.has_ground_truth());
  EXPECT_EQ(dataset.ground_truth().front().t_ns, epoch);

  const auto tum = slam::io::ReadTum((dir / "groundtruth.tum").string());
  ASSERT_EQ(tum.size(), 3u);
  for (size_t i = 0; i < tum.size(); ++i) EXPECT_EQ(tum[i].t_ns, dataset.frame_time_ns(i)) << "groundtruth.tum row " << i;
  EXPECT_EQ(slam::io::ParseSecondsText(FirstLineOf(dir / "kitti/times.txt"), "times.txt"), epoch)
      << "KITTI times.txt, exact to the nanosecond";
  EXPECT_EQ(std::stoll(FirstLineOf(dir / "timestamps.txt")), epoch) << "ORB-SLAM3 times file";
  std::ifstream scenario_yaml(dir / "scenario.yaml");
  const std::string text((std::istreambuf_iterator<char>(scenario_yaml)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("start_epoch_ns: 1403636579763555584"), std::string::npos) << "written back in effect";
  std::filesystem::remove_all(dir);
}

TEST(EpochStart, DefaultIsARealisticNonZeroEpoch) {
  const Scenario s = ParseScenarioText("name: d\npath: {segments: [{line: {to: [1, 0]}}]}\n", "d.yaml");
  EXPECT_GT(s.start_epoch_ns, int64_t{1000000000} * 1000000000) << "after 2001-09-09 in Unix nanoseconds";
  EXPECT_THROW(ParseScenarioText("name: d\nstart_epoch_ns: -1\npath: {segments: [{line: {to: [1, 0]}}]}\n", "d.yaml"),
               std::exception);
}

}  // namespace
}  // namespace regolith::scenarios
