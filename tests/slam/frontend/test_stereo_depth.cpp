// SGM depth on exact synthetic stereo pairs of textured planes (DESIGN.md §4 slam/frontend):
// the relative depth error within 4 m must be small (median, 90th percentile) and unbiased
// (signed mean), and the range, texture and calibration checks of the cloud hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "slam/frontend/stereo_depth.h"
#include "tests/slam/frontend/depth_error_stats.h"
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

// Median alone lets a scale bias through (1.5 % passes a 2 % median bound), so the signed mean
// and the 90th percentile of the relative error are bounded too.
TEST_P(StereoDepthTest, DepthErrorWithinFourMetresIsSmallAndUnbiased) {
  const PlaneCase& pc = GetParam();
  const StereoCalibration calib = testing::MakeCalibration();
  testing::TexturedPlane plane{pc.n.normalized(), pc.c, 0.006, testing::MakeTexture(1024, 7)};
  cv::Mat depth_gt;
  const StereoFrame frame =
      testing::RenderStereo(plane, Eigen::Isometry3d::Identity(), calib, 1.0, 11, &depth_gt);
  const StereoDepthConfig config;
  const cv::Mat depth = DisparityToDepth(ComputeDisparity(frame.left, frame.right, config), calib);

  std::vector<double> signed_rel;
  int in_range = 0;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z_gt = depth_gt.at<float>(v, u);
      if (!(z_gt > 0.0f && z_gt <= 4.0f)) continue;
      ++in_range;
      const float z = depth.at<float>(v, u);
      if (z > 0.0f) signed_rel.push_back((z - z_gt) / z_gt);
    }
  ASSERT_GT(in_range, 10000) << pc.name << ": too few ground-truth pixels within 4 m";
  const double coverage = static_cast<double>(signed_rel.size()) / in_range;
  EXPECT_GT(coverage, 0.7) << pc.name << ": SGM matched too few pixels within 4 m";
  const testing::ErrorStats stats = testing::Stats(signed_rel);
  EXPECT_LT(stats.median_abs, 0.02) << pc.name << ": median relative depth error over " << signed_rel.size() << " pixels";
  // Measured: |mean| 0.12–0.55 % (SGBM's subpixel fit locks a fronto-parallel plane at 20.88 px to
  // 21.0 px), p90 0.6–1.1 %; a 1.5 % scale error moves every case past both bounds.
  EXPECT_LT(std::abs(stats.mean_signed), 0.0075) << pc.name << ": mean signed relative depth error (scale bias)";
  EXPECT_LT(stats.p90_abs, 0.02) << pc.name << ": 90th percentile of the relative depth error";
  RecordProperty("median_rel_error", std::to_string(stats.median_abs));
  RecordProperty("mean_signed_rel_error", std::to_string(stats.mean_signed));
  RecordProperty("p90_rel_error", std::to_string(stats.p90_abs));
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
      expected += (z >= config.min_range_m && z <= CloudMaxRange(calib, config)) ? 1 : 0;
    }
  EXPECT_EQ(cloud->size(), expected) << "points within [min_range, max_range] on the stride grid";
  for (const auto& p : *cloud) {
    EXPECT_LE(p.z, CloudMaxRange(calib, config) + 1e-6) << "point beyond the range where sigma_z passes its bound";
    EXPECT_EQ(p.r, 77) << "grey colour";
    const double u = calib.fx() * p.x / p.z + calib.cx(), v = calib.fy() * p.y / p.z + calib.cy();
    EXPECT_NEAR(std::fmod(u + 1e-3, 3.0), 0.0, 2e-3) << "u on the stride grid";
    EXPECT_NEAR(depth.at<float>(static_cast<int>(std::lround(v)), static_cast<int>(std::lround(u))), p.z, 1e-5)
        << "point back-projects from its pixel";
  }
}

// Issue 13: the cloud ends where σ_z = z²·σ_d/(f·b) passes its bound, so each rig has its own
// range (a wider baseline sees farther), capped by max_range_m.
TEST(StereoDepth, CloudRangeFollowsTheExpectedDepthError) {
  StereoDepthConfig config;
  config.disparity_sigma_px = 0.25;
  config.max_depth_sigma_m = 0.15;
  const StereoCalibration dlr = testing::MakeCalibration(), half = testing::MakeCalibration(0.5);
  const double z_dlr = std::sqrt(0.15 * 580.0 * 0.09 / 0.25);  // 5.60 m
  EXPECT_NEAR(CloudMaxRange(dlr, config), z_dlr, 1e-9);
  EXPECT_NEAR(CloudMaxRange(half, config), z_dlr / std::sqrt(2.0), 1e-9) << "half the focal length";
  EXPECT_NEAR(DepthSigma(CloudMaxRange(dlr, config), dlr, config), 0.15, 1e-12);
  StereoCalibration wide = dlr;
  wide.baseline_m = 0.3;
  EXPECT_GT(CloudMaxRange(wide, config), 10.0) << "a 30 cm baseline keeps depth farther out";
  config.max_range_m = 8.0;
  EXPECT_DOUBLE_EQ(CloudMaxRange(wide, config), 8.0) << "max_range_m caps it";

  cv::Mat depth(dlr.height, dlr.width, CV_32F, cv::Scalar(5.5f));
  depth.rowRange(0, 100).setTo(5.7f);  // beyond 5.60 m: σ_z = 0.156 m > 0.15 m
  const cv::Mat left(depth.size(), CV_8UC1, cv::Scalar(77));
  const Cloud::Ptr cloud = DepthToCloud(depth, left, dlr, config);
  for (const auto& p : *cloud) ASSERT_FLOAT_EQ(p.z, 5.5f) << "a point with sigma_z above the bound entered";
  EXPECT_EQ(cloud->size(), size_t((dlr.height - 100 + 1) / 2) * size_t((dlr.width + 1) / 2));
}

// Issue 13: no disparity where the image has no texture (sky, flat shadow), even with noise.
TEST(StereoDepth, TexturelessRegionsGetNoDisparity) {
  const StereoCalibration calib = testing::MakeCalibration(0.5);
  testing::TexturedPlane plane{Eigen::Vector3d(0, 0, 1), 2.0, 0.006, testing::MakeTexture(1024, 5)};
  StereoFrame frame = testing::RenderStereo(plane, Eigen::Isometry3d::Identity(), calib, 1.0, 3);
  // The top third becomes a flat sky with sensor noise (σ = 0.5 grey), different in each image.
  const cv::Rect sky(0, 0, calib.width, calib.height / 3);
  for (cv::Mat* image : {&frame.left, &frame.right}) {
    cv::Mat noise(sky.size(), CV_32F);
    cv::RNG(image == &frame.left ? 1 : 2).fill(noise, cv::RNG::NORMAL, 12.0, 0.5);
    noise.convertTo((*image)(sky), CV_8U);
  }
  const StereoDepthConfig config;
  const cv::Mat mask = TextureMask(frame.left, config);
  const cv::Mat disparity = ComputeDisparity(frame.left, frame.right, config);
  const cv::Rect inner_sky(8, 8, calib.width - 16, calib.height / 3 - 16);
  EXPECT_EQ(cv::countNonZero(mask(inner_sky)), 0) << "noise alone is not texture";
  EXPECT_EQ(cv::countNonZero(disparity(inner_sky) > 0.0f), 0) << "SGM must not match noise in the sky";
  const cv::Rect ground(64, calib.height / 2, calib.width - 128, calib.height / 2 - 8);
  EXPECT_GT(cv::countNonZero(mask(ground)), 0.95 * ground.area()) << "the textured plane passes the texture test";
  EXPECT_GT(cv::countNonZero(disparity(ground) > 0.0f), 0.8 * ground.area()) << "and keeps its disparity";
  StereoDepthConfig off = config;
  off.min_texture_grey = 0.0;
  EXPECT_GT(cv::countNonZero(ComputeDisparity(frame.left, frame.right, off)(inner_sky) > 0.0f), 0)
      << "without the texture test SGM does match noise (the test would pass by construction otherwise)";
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
