// Seconds written by the sim exporters (KITTI times.txt, TUM ground truth) come from the integer
// nanoseconds: exact at an epoch-scale start, one leading sign for negative stamps, and read back
// to the same nanoseconds by the SLAM side's parser.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/export/ground_truth.h"
#include "sim/export/kitti_writer.h"
#include "slam/io/output_writers.h"
#include "slam/io/time_stamp.h"

namespace regolith::sim {
namespace {

TEST(TimeText, NegativeAndEpochStamps) {
  EXPECT_EQ(SecondsText(-5), "-0.000000005");
  EXPECT_EQ(SecondsText(-1000000001), "-1.000000001");
  EXPECT_EQ(SecondsText(1700000000123456789), "1700000000.123456789");
  EXPECT_EQ(SecondsText(0), "0.000000000");
}

TEST(TimeText, KittiTimesAndTumAreExactAtAnEpochScaleStart) {
  const auto dir = std::filesystem::temp_directory_path() / ("regolith_time_text_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  StereoRigConfig rig;
  rig.width = 16;
  rig.height = 12;
  rig.fx = 15.0;
  const std::vector<int64_t> stamps = {1700000000000000000, 1700000000100000001, 1700000000199999999};
  {
    KittiWriter writer((dir / "kitti").string(), rig);
    const cv::Mat image(rig.height, rig.width, CV_8UC1, cv::Scalar(3));
    for (int64_t t : stamps) writer.AddStereoFrame(t, image, image, Eigen::Isometry3d::Identity());
  }
  std::ifstream times(dir / "kitti/times.txt");
  std::vector<int64_t> read;
  for (std::string line; std::getline(times, line);) read.push_back(slam::io::ParseSecondsText(line, "times.txt"));
  EXPECT_EQ(read, stamps) << "times.txt must keep every nanosecond (a double keeps ~0.2 us at 1.7e9 s)";

  WriteTumTrajectory((dir / "gt.tum").string(), stamps, std::vector<Eigen::Isometry3d>(3, Eigen::Isometry3d::Identity()));
  const auto tum = slam::io::ReadTum((dir / "gt.tum").string());
  ASSERT_EQ(tum.size(), stamps.size());
  for (size_t i = 0; i < stamps.size(); ++i) EXPECT_EQ(tum[i].t_ns, stamps[i]) << "TUM row " << i;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regolith::sim
