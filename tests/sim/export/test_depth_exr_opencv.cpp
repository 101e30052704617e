// Depth EXR files read as metric depth by a tool nobody here wrote: OpenCV's own cv::imread
// (IMREAD_UNCHANGED), which returns zeros for a channel named "Z" (issue 12).
#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <cstdlib>
#include <filesystem>

#include "sim/export/depth_exr.h"
#include "sim/render/exr_io.h"

namespace regolith::sim {
namespace {

TEST(DepthExrOpenCv, ImreadUnchangedReturnsTheMetricDepth) {
  ::setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 1);  // Debian's OpenCV reads EXR only when asked to
  const auto dir = std::filesystem::temp_directory_path() / ("regolith_depth_cv_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  cv::Mat depth(19, 29, CV_32FC1);
  cv::RNG(9).fill(depth, cv::RNG::UNIFORM, 0.3, 40.0);
  depth.at<float>(2, 3) = 0.0f;  // no hit
  const std::string path = (dir / "d.exr").string();
  WriteDepthExr(path, depth);
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty()) << "OpenCV cannot read " << path;
  ASSERT_EQ(back.type(), CV_32FC1) << "one float channel";
  ASSERT_EQ(back.size(), depth.size());
  EXPECT_EQ(cv::norm(back, depth, cv::NORM_INF), 0.0) << "depth in metres, exactly as written";
  EXPECT_EQ(back.at<float>(2, 3), 0.0f) << "0 = no hit";
  EXPECT_EQ(cv::norm(ReadDepthExr(path), depth, cv::NORM_INF), 0.0) << "and our own reader agrees";
  // A depth from before the rename (channel Z) still reads with our reader.
  WriteExrFloat((dir / "old.exr").string(), depth, "Z");
  EXPECT_EQ(cv::norm(ReadDepthExr((dir / "old.exr").string()), depth, cv::NORM_INF), 0.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regolith::sim
