// SGM depth on exact synthetic stereo pairs of textured planes (DESIGN.md §4 slam/frontend):
// the median relative depth error within 4 m must stay below 2 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "slam/frontend/stereo_depth.h"
#include "tests/slam/frontend/synthetic_stereo.h"

namespace regolith::slam {
namespace {

struct PlaneCase {
  const char* name;
  Eigen::Vector3d n;  ///< camera-frame normal (camera = world here)
  double c;           ///< n·X = c [m]
};
void PrintTo(const PlaneCase& pc, std::ostream* os) { *os << pc.name; }

// A ground plane 1 m below a camera tilted 20° down (the default mast), a fronto-parallel
// plane at 2.5 m and one slanted 35° about the vertical axis.
std::vector<PlaneCase> Cases() {
  const double tilt = 20.0 * M_PI / 180.0, yaw = 35.0 * M_PI / 180.0;
  return {{"ground_1m_tilt20", Eigen::Vector3d(0.0, std::cos(tilt), std::sin(tilt)), 1.0},
          {"fronto_2p5m", Eigen::Vector3d(0.0, 0.0, 1.0), 2.5},
          {"slanted_yaw35", Eigen::Vector3d(std::sin(yaw), 0.0, std::cos(yaw)), 2.0}};
}

class StereoDepthTest : public ::testing::TestWithParam<PlaneCase> {};

TEST_P(StereoDepthTest, MedianDepthErrorBelowTwoPercentWithinFourMetres) {
  const PlaneCase& pc = GetParam();
  const StereoCalibration calib = testing::MakeCalibration();
  testing::TexturedPlane plane{pc.n.normalized(), pc.c, 0.006, testing::MakeTexture(1024, 7)};
  cv::Mat depth_gt;
  const StereoFrame frame =
      testing::RenderStereo(plane, Eigen::Isometry3d::Identity(), calib, 1.0, 11, &depth_gt);
  const StereoDepthConfig config;
  const cv::Mat depth = DisparityToDepth(ComputeDisparity(frame.left, frame.right, config), calib);

  std::vector<double> rel_errors;
  int in_range = 0;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z_gt = depth_gt.at<float>(v, u);
      if (!(z_gt > 0.0f && z_gt <= 4.0f)) continue;
      ++in_range;
      const float z = depth.at<float>(v, u);
      if (z > 0.0f) rel_errors.push_back(std::abs(z - z_gt) / z_gt);
    }
  ASSERT_GT(in_range, 10000) << pc.name << ": too few ground-truth pixels within 4 m";
  const double coverage = static_cast<double>(rel_errors.size()) / in_range;
  EXPECT_GT(coverage, 0.7) << pc.name << ": SGM matched too few pixels within 4 m";
  std::nth_element(rel_errors.begin(), rel_errors.begin() + rel_errors.size() / 2, rel_errors.end());
  const double median = rel_errors[rel_errors.size() / 2];
  EXPECT_LT(median, 0.02) << pc.name << ": median relative depth error " << median
                          << " over " << rel_errors.size() << " pixels";
  RecordProperty("median_rel_error", std::to_string(median));
  RecordProperty("coverage", std::to_string(coverage));
}

INSTANTIATE_TEST_SUITE_P(Planes, StereoDepthTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(StereoDepth, CloudRespectsRangeStrideAndBackProjection) {
  const StereoCalibration calib = testing::MakeCalibration(0.5);
  cv::Mat depth(calib.height, calib.width, CV_32F);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) depth.at<float>(v, u) = 0.5f + 0.03f * v;  // 0.5..8.2 m
  cv::Mat left(depth.size(), CV_8UC1, cv::Scalar(77));
  StereoDepthConfig config;
  config.cloud_stride_px = 3;
  const Cloud::Ptr cloud = DepthToCloud(depth, left, calib, config);
  ASSERT_FALSE(cloud->empty());
  size_t expected = 0;
  for (int v = 0; v < depth.rows; v += 3)
    for (int u = 0; u < depth.cols; u += 3) {
      const float z = depth.at<float>(v, u);
      expected += (z >= config.min_range_m && z <= config.max_range_m) ? 1 : 0;
    }
  EXPECT_EQ(cloud->size(), expected) << "points within [min_range, max_range] on the stride grid";
  for (const auto& p : *cloud) {
    EXPECT_LE(p.z, config.max_range_m + 1e-6) << "point beyond max range";
    EXPECT_EQ(p.r, 77) << "grey colour";
    const double u = calib.fx() * p.x / p.z + calib.cx(), v = calib.fy() * p.y / p.z + calib.cy();
    EXPECT_NEAR(std::fmod(u + 1e-3, 3.0), 0.0, 2e-3) << "u on the stride grid";
    EXPECT_NEAR(depth.at<float>(static_cast<int>(std::lround(v)), static_cast<int>(std::lround(u))), p.z, 1e-5)
        << "point back-projects from its pixel";
  }
}

TEST(StereoDepth, DisparityToDepthIsFocalTimesBaselineOverDisparity) {
  const StereoCalibration calib = testing::MakeCalibration();
  cv::Mat disparity = (cv::Mat_<float>(1, 3) << -1.0f, 10.0f, 52.2f);
  const cv::Mat depth = DisparityToDepth(disparity, calib);
  EXPECT_EQ(depth.at<float>(0, 0), 0.0f) << "invalid disparity gives no depth";
  EXPECT_NEAR(depth.at<float>(0, 1), 580.0 * 0.09 / 10.0, 1e-5);
  EXPECT_NEAR(depth.at<float>(0, 2), 1.0, 1e-5);
}

TEST(StereoDepth, RejectsBadInputWithAClearMessage) {
  StereoDepthConfig config;
  config.num_disparities_px = 50;
  std::string why;
  EXPECT_FALSE(config.IsValid(&why));
  EXPECT_NE(why.find("num_disparities_px"), std::string::npos) << why;
  const cv::Mat a(10, 10, CV_8UC1, cv::Scalar(0)), b(10, 12, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(ComputeDisparity(a, b, StereoDepthConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace regolith::slam
