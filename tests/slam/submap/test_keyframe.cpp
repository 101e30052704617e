// Keyframe features: bucketed ORB over the grid, 256-bit descriptors, and 3D points from the
// disparity that reproject to their features and lie on the true surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "slam/submap/keyframe.h"
#include "tests/slam/submap/rover_scene.h"

namespace regolith::slam {
namespace {

const Eigen::Isometry3d kBody = testing::BodyPose(1.0, -2.0, 0.3);

TEST(Keyframe, FeaturesAreBucketedOverTheGrid) {
  const StereoCalibration calib = testing::MastCalibration(1.0);
  const DepthFrame frame = testing::ExactDepthFrame(testing::Ground(), kBody, calib, 0);
  KeyframeConfig config;
  Keyframe kf;
  ExtractKeyframeFeatures(frame.left, frame.disparity_px, calib, config, &kf);
  ASSERT_GT(kf.keypoints.size(), 600u) << "a textured ground should give many features";
  EXPECT_LE(kf.keypoints.size(), static_cast<size_t>(config.max_features));
  EXPECT_EQ(kf.descriptors.rows, static_cast<int>(kf.keypoints.size()));
  EXPECT_EQ(kf.descriptors.cols, 32) << "256-bit ORB";
  EXPECT_EQ(kf.descriptors.type(), CV_8U);
  EXPECT_EQ(kf.p_cam.size(), kf.keypoints.size());
  std::vector<int> per_cell(static_cast<size_t>(config.grid_cols * config.grid_rows), 0);
  for (const auto& kp : kf.keypoints)
    ++per_cell[static_cast<size_t>(std::min(config.grid_rows - 1, static_cast<int>(kp.pt.y * config.grid_rows / calib.height)) * config.grid_cols +
                                   std::min(config.grid_cols - 1, static_cast<int>(kp.pt.x * config.grid_cols / calib.width)))];
  const int occupied = static_cast<int>(std::count_if(per_cell.begin(), per_cell.end(), [](int n) { return n > 0; }));
  EXPECT_LE(*std::max_element(per_cell.begin(), per_cell.end()), config.max_per_cell);
  // The top row of cells is mostly sky (above the horizon of the 20° tilted camera).
  EXPECT_GE(occupied, (config.grid_rows - 1) * config.grid_cols) << "features should cover the ground cells";
  EXPECT_EQ(kf.image.size(), frame.left.size());
}

// Each 3D point reprojects to its keypoint within 1 px and lies on the ground plane z = 0.
void ExpectPointsOnGround(const Keyframe& kf, const StereoCalibration& calib, double tol_m, int min_with_depth) {
  const Eigen::Isometry3d T_world_cam = kBody * calib.T_body_cam;
  ASSERT_GE(kf.NumWithDepth(), min_with_depth);
  std::vector<double> height_err;
  for (size_t i = 0; i < kf.keypoints.size(); ++i) {
    if (!kf.p_cam[i]) continue;
    const Eigen::Vector3d& p = *kf.p_cam[i];
    const double u = calib.fx() * p.x() / p.z() + calib.cx(), v = calib.fy() * p.y() / p.z() + calib.cy();
    EXPECT_LT(std::hypot(u - kf.keypoints[i].pt.x, v - kf.keypoints[i].pt.y), 1.0) << "feature " << i;
    height_err.push_back(std::abs((T_world_cam * p).z()));
  }
  std::nth_element(height_err.begin(), height_err.begin() + height_err.size() / 2, height_err.end());
  EXPECT_LT(height_err[height_err.size() / 2], tol_m) << "median distance of feature points to the ground";
}

TEST(Keyframe, PointsFromExactDisparityReprojectAndLieOnTheSurface) {
  const StereoCalibration calib = testing::MastCalibration(1.0);
  const DepthFrame frame = testing::ExactDepthFrame(testing::Ground(), kBody, calib, 0);
  Keyframe kf;
  ExtractKeyframeFeatures(frame.left, frame.disparity_px, calib, KeyframeConfig{}, &kf);
  ExpectPointsOnGround(kf, calib, 0.002, 500);
  for (const auto& p : kf.p_cam)
    if (p) {
      EXPECT_LE(p->z(), KeyframeConfig{}.max_depth_m) << "3D point beyond max depth";
    }
}

TEST(Keyframe, PointsFromSgmDisparityReprojectAndLieOnTheSurface) {
  const StereoCalibration calib = testing::MastCalibration(1.0);
  const StereoFrame pair = testing::RenderStereo(testing::Ground(), kBody * calib.T_body_cam, calib, 1.0, 3);
  const DepthFrame frame = ComputeDepthFrame(pair, calib, StereoDepthConfig{});
  Keyframe kf;
  ExtractKeyframeFeatures(frame.left, frame.disparity_px, calib, KeyframeConfig{}, &kf);
  ExpectPointsOnGround(kf, calib, 0.02, 400);
}

TEST(Keyframe, DownscaledImageAndConfigChecks) {
  const StereoCalibration calib = testing::MastCalibration(0.5);
  const DepthFrame frame = testing::ExactDepthFrame(testing::Ground(), kBody, calib, 0);
  KeyframeConfig config;
  config.image_scale = 0.5;
  Keyframe kf;
  ExtractKeyframeFeatures(frame.left, frame.disparity_px, calib, config, &kf);
  EXPECT_EQ(kf.image.cols, calib.width / 2);
  EXPECT_DOUBLE_EQ(kf.image_scale, 0.5);
  config.grid_cols = 0;
  std::string why;
  EXPECT_FALSE(config.IsValid(&why));
  EXPECT_NE(why.find("grid_cols"), std::string::npos) << why;
}

}  // namespace
}  // namespace regolith::slam
