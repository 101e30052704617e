// Bad input gives one clear error naming the field and value; EXR round trip and bad paths.
#include <gtest/gtest.h>

#include <stdexcept>

#include "render_test_util.h"
#include "sim/render/exr_io.h"
#include "sim/render/renderer.h"

namespace regolith::sim {
namespace {

TEST(Errors, SunBelowTheHorizon) {
  std::string why;
  EXPECT_FALSE(testing::Sun(0, 0).IsValid(&why));
  EXPECT_EQ(why, "sun_elevation_deg: 0 must be in (0, 90]");
  EXPECT_FALSE(testing::Sun(0, -5).IsValid(&why));
  const terrain::Terrain t = testing::MakeTerrain(2.0, 0.1, [](double, double) { return 0.0; });
  const StereoRenderer r(t, testing::SmallRig(), RenderConfig{});
  EXPECT_THROW(r.Render(Eigen::Isometry3d::Identity(), testing::Sun(0, -1), 0), std::invalid_argument);
}

TEST(Errors, BadConfigsAreRejectedWithTheField) {
  EXPECT_THROW(ParseBrdf("phong"), std::invalid_argument);
  EXPECT_EQ(ParseBrdf("oren_nayar"), Brdf::kOrenNayar);
  for (Brdf b : {Brdf::kLambert, Brdf::kOrenNayar, Brdf::kLommelSeeliger, Brdf::kHapke})
    EXPECT_EQ(ParseBrdf(BrdfName(b)), b);
  std::string why;
  RenderConfig c;
  c.samples_per_pixel = 3;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_EQ(why, "spp: 3 must be a square: 1, 4, 9, ... 64");
  StereoRigConfig rig;
  rig.baseline_m = -0.1;
  EXPECT_FALSE(rig.IsValid(&why));
  EXPECT_EQ(why, "baseline_m: -0.1 must be > 0");
  const terrain::Terrain t = testing::MakeTerrain(2.0, 0.1, [](double, double) { return 0.0; });
  EXPECT_THROW(StereoRenderer(t, rig, RenderConfig{}), std::invalid_argument);
  terrain::Terrain broken = t;
  broken.height.z.resize(3);
  EXPECT_THROW(StereoRenderer(broken, StereoRigConfig{}, RenderConfig{}), std::invalid_argument);
}

TEST(Errors, ExrRoundTripAndUnwritablePath) {
  cv::Mat depth(7, 11, CV_32FC1);
  for (int i = 0; i < depth.rows * depth.cols; ++i) depth.at<float>(i / 11, i % 11) = 0.1f * i + 1e-3f;
  const std::string path = ::testing::TempDir() + "/regolith_depth_test.exr";
  WriteExrFloat(path, depth);
  const cv::Mat back = ReadExrFloat(path);
  EXPECT_EQ(cv::norm(depth, back, cv::NORM_INF), 0.0) << "float EXR is lossless";
  try {
    WriteExrFloat("/nonexistent_dir_regolith/depth.exr", depth);
    FAIL() << "writing into a missing folder must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_regolith/depth.exr"), std::string::npos) << e.what();
  }
}

TEST(Camera, UndistortInvertsDistort) {
  PinholeCamera cam;
  cam.k1 = -0.2;
  cam.k2 = 0.05;
  cam.p1 = 0.001;
  cam.p2 = -0.002;
  for (double x = -0.6; x <= 0.6; x += 0.2)
    for (double y = -0.45; y <= 0.45; y += 0.15) {
      const Eigen::Vector2d p(x, y);
      EXPECT_LT((cam.Undistort(cam.Distort(p)) - p).norm(), 1e-9) << x << ", " << y;
    }
}

}  // namespace
}  // namespace regolith::sim
