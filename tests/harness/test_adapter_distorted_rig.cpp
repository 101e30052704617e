// A rig with lens distortion: the in-memory adapter (ToCalibration, ToStereoFrame on the raw
// renders) and the on-disk path (EuRoC written by simulate, read and rectified by the reader)
// hand the SLAM core the same rectified calibration and the same rectified images.
#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <filesystem>

#include "scenarios/adapter.h"
#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "slam/io/euroc_reader.h"

namespace regolith::scenarios {
namespace {

const char* kDistorted = R"(name: tiny_distorted
seed: 78
terrain: {preset: etna, size_m: 6, resolution_m: 0.1, rocks: {enabled: false}}
rig: {width: 96, height: 72, fx: 80, baseline_m: 0.12, mast_m: 0.8, tilt_deg: 15, k1: -0.2, k2: 0.05, p1: 0.001}
path:
  segments:
    - line: {to: [1, 0]}
)";

TEST(AdapterDistortedRig, InMemoryAndOnDiskPathsAgree) {
  const Scenario s = ParseScenarioText(kDistorted, "tiny_distorted.yaml");
  const auto dir = std::filesystem::temp_directory_path() / ("regolith_adapter_distorted_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  SimulateOptions options;
  options.max_frames = 1;
  SimulateToDataset(s, dir.string(), options);
  const auto dataset = slam::io::EurocDataset::Open(dir.string());
  ASSERT_TRUE(dataset.rectifies()) << "a distorted rig must be rectified on load";

  const slam::io::StereoRectifier rectifier = ToRectifier(s.rig);
  ASSERT_TRUE(rectifier.remaps()) << "the adapter must rectify a distorted rig too";
  const slam::StereoCalibration in_memory = ToCalibration(s.rig), &on_disk = dataset.calibration();
  EXPECT_TRUE(in_memory.K.isApprox(on_disk.K, 1e-9)) << in_memory.K << "\nvs\n" << on_disk.K;
  EXPECT_NEAR(in_memory.baseline_m, on_disk.baseline_m, 1e-9);
  EXPECT_TRUE(in_memory.T_body_cam.isApprox(on_disk.T_body_cam, 1e-9))
      << in_memory.T_body_cam.matrix() << "\nvs\n" << on_disk.T_body_cam.matrix();
  const sim::PinholeCamera ideal = s.rig.Camera();
  EXPECT_GT(std::abs(in_memory.fx() - ideal.fx), 1e-3) << "undistorting a barrel lens changes the focal length";

  // The raw renders (8-bit PNG, lossless) through the adapter equal the reader's rectified frame.
  sim::StereoPair raw;
  const int64_t t_ns = dataset.frame_time_ns(0);
  const std::string name = std::to_string(t_ns) + ".png";
  raw.left.image = cv::imread((dir / "mav0/cam0/data" / name).string(), cv::IMREAD_GRAYSCALE);
  raw.right.image = cv::imread((dir / "mav0/cam1/data" / name).string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(raw.left.image.empty());
  const slam::StereoFrame from_memory = ToStereoFrame(t_ns, raw, rectifier), from_disk = dataset.LoadFrame(0);
  EXPECT_EQ(cv::norm(from_memory.left, from_disk.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(from_memory.right, from_disk.right, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(from_memory.left, raw.left.image, cv::NORM_L1), 0.0) << "the raw render is not handed on as rectified";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regolith::scenarios
