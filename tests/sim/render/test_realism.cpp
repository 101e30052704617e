// Realism smoke check (issue 2 targets) on small generated terrains: ORB finds >= 500 features
// over >= 70 % of an 8x6 grid, and StereoSGBM (the SLAM front end's settings) matches >= 80 % of
// ground pixels closer than 6 m with a median error < 0.5 px against f·b/z.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>

#include <algorithm>
#include <cmath>

#include "sim/render/renderer.h"
#include "terrain/terrain.h"

namespace regolith::sim {
namespace {

struct RealismCase {
  const char* preset;
  double elevation_deg;
};

class Realism : public ::testing::TestWithParam<RealismCase> {};

TEST_P(Realism, OrbAndSgmFindWhatSlamNeeds) {
  const RealismCase rc = GetParam();
  const terrain::Terrain t = terrain::Generate(terrain::MakePresetConfig(terrain::ParsePreset(rc.preset), 7, 14.0));
  const StereoRigConfig rig;
  const StereoRenderer renderer(t, rig, RenderConfig{});
  Lighting sun;
  sun.sun_azimuth_rad = 135.0 * M_PI / 180.0;
  sun.sun_elevation_rad = rc.elevation_deg * M_PI / 180.0;
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  T_world_body.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_body.translation() = Eigen::Vector3d(-2.0, -1.0, t.GroundHeight(-2.0, -1.0));
  const StereoPair pair = renderer.Render(T_world_body, sun, 0);

  std::vector<cv::KeyPoint> keypoints;
  cv::ORB::create(5000)->detect(pair.left.image, keypoints);
  std::vector<int> cells(48, 0);
  for (const cv::KeyPoint& k : keypoints)
    ++cells[std::min(5, static_cast<int>(k.pt.y * 6 / rig.height)) * 8 + std::min(7, static_cast<int>(k.pt.x * 8 / rig.width))];
  const double coverage = std::count_if(cells.begin(), cells.end(), [](int c) { return c > 0; }) / 48.0;
  EXPECT_GE(keypoints.size(), 500u) << rc.preset << " el " << rc.elevation_deg;
  EXPECT_GE(coverage, 0.7) << rc.preset << " el " << rc.elevation_deg;

  // StereoSGBM as slam/frontend configures it (5x5 block, P1 8·25, P2 32·25, 64 disparities, 3-way).
  cv::Mat fixed, disparity;
  cv::StereoSGBM::create(0, 64, 5, 8 * 25, 32 * 25, 1, 31, 10, 100, 2, cv::StereoSGBM::MODE_SGBM_3WAY)
      ->compute(pair.left.image, pair.right.image, fixed);
  fixed.convertTo(disparity, CV_32F, 1.0 / cv::StereoMatcher::DISP_SCALE);
  const float fb = static_cast<float>(rig.fx * rig.baseline_m);
  std::vector<float> errors;
  int ground = 0;
  for (int v = 0; v < rig.height; ++v)
    for (int u = 0; u < rig.width; ++u) {
      const float z = pair.left.depth.at<float>(v, u);
      if (pair.left.semantic.at<uint8_t>(v, u) != static_cast<uint8_t>(terrain::SurfaceId::kGround) || z <= 0 || z >= 6)
        continue;
      ++ground;
      if (disparity.at<float>(v, u) > 0.0f) errors.push_back(std::abs(disparity.at<float>(v, u) - fb / z));
    }
  ASSERT_GT(ground, rig.width * rig.height / 4) << rc.preset;
  EXPECT_GE(static_cast<double>(errors.size()) / ground, 0.8) << rc.preset << " el " << rc.elevation_deg;
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.5) << rc.preset << " el " << rc.elevation_deg;
}

INSTANTIATE_TEST_SUITE_P(Presets, Realism,
                         ::testing::Values(RealismCase{"etna", 20}, RealismCase{"lunar", 40}, RealismCase{"mars", 60}),
                         [](const ::testing::TestParamInfo<RealismCase>& info) {
                           return std::string(info.param.preset) + "_el" + std::to_string(static_cast<int>(info.param.elevation_deg));
                         });

}  // namespace
}  // namespace regolith::sim
