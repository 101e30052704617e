// Sensor statistics (EMVA 1288 photon transfer) and determinism of rendered images.
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_util.h"
#include "sim/render/renderer.h"
#include "sim/render/sensor.h"

namespace regolith::sim {
namespace {

TEST(Sensor, PhotonTransferMatchesShotPlusReadPlusQuantisationNoise) {
  SensorConfig sc;
  sc.auto_exposure = false;
  sc.gamma = 1.0;
  sc.full_well_e = 10000.0;
  sc.read_noise_e = 12.0;
  sc.vignetting = 0.0;  // a flat field stays flat
  PinholeCamera cam;
  cam.width = 400;
  cam.height = 300;
  const SensorModel sensor(sc, cam);
  const double L = 0.05, gain = 1e5;  // 5000 e- = half the full well
  const cv::Mat img = sensor.Expose(cv::Mat(cam.height, cam.width, CV_32FC1, cv::Scalar(L)), gain, 7);
  cv::Scalar mean, stddev;
  cv::meanStdDev(img, mean, stddev);
  const double e = L * gain, dn_per_e = 255.0 / sc.full_well_e;
  const double expected_var = (e + sc.read_noise_e * sc.read_noise_e) * dn_per_e * dn_per_e + 1.0 / 12.0;
  EXPECT_NEAR(mean[0], e * dn_per_e, 0.05) << "mean DN";
  EXPECT_NEAR(stddev[0] * stddev[0], expected_var, 0.05 * expected_var) << "temporal variance in DN²";
}

TEST(Sensor, AutoExposurePutsThe99thPercentileAt90PercentOfFullWell) {
  SensorConfig sc;
  sc.noise = false;
  sc.gamma = 1.0;
  PinholeCamera cam;
  cv::Mat radiance(120, 160, CV_32FC1);
  for (int v = 0; v < radiance.rows; ++v)
    for (int u = 0; u < radiance.cols; ++u) radiance.at<float>(v, u) = 0.001f * (1 + (u * 7 + v * 13) % 100);
  const SensorModel sensor(sc, cam);
  const double gain = sensor.ExposureFor(radiance);
  EXPECT_NEAR(gain * 0.1 / sc.full_well_e, 0.9, 0.02) << "99th percentile of radiance is ~0.099-0.1";
}

terrain::Terrain BumpyTerrain() {
  terrain::Terrain t = testing::MakeTerrain(10.0, 0.05, [](double x, double y) { return 0.1 * std::sin(2 * x) * std::sin(1.7 * y); });
  // Textured albedo, so the images have content.
  terrain::AlbedoConfig ac;
  t.albedo = terrain::AlbedoField(ac, 5);
  testing::AddCubeRock(&t, 1.5, 0.2, -0.05, 0.3, 0.15f);
  return t;
}

TEST(Determinism, SameSeedAndPoseGiveByteIdenticalImages) {
  const terrain::Terrain t = BumpyTerrain();
  RenderConfig config;
  config.samples_per_pixel = 4;
  const StereoRenderer a(t, testing::SmallRig(), config), b(t, testing::SmallRig(), config);
  const Lighting sun = testing::Sun(120, 30);
  const StereoPair pa = a.Render(Eigen::Isometry3d::Identity(), sun, 5);
  const StereoPair pb = b.Render(Eigen::Isometry3d::Identity(), sun, 5);
  for (const auto& [x, y, what] : {std::tuple{pa.left.image, pb.left.image, "left"},
                                   std::tuple{pa.right.image, pb.right.image, "right"},
                                   std::tuple{pa.left.semantic, pb.left.semantic, "semantic"}})
    EXPECT_EQ(cv::norm(x, y, cv::NORM_INF), 0.0) << what << " differs between identical renders";
  EXPECT_EQ(cv::norm(pa.left.depth, pb.left.depth, cv::NORM_INF), 0.0) << "depth differs";
  // Another frame index draws other noise; another seed too.
  const StereoPair pc = a.Render(Eigen::Isometry3d::Identity(), sun, 6);
  EXPECT_GT(cv::norm(pa.left.image, pc.left.image, cv::NORM_L1), 0.0) << "noise must depend on the frame";
  config.seed = 43;
  const StereoRenderer c(t, testing::SmallRig(), config);
  EXPECT_GT(cv::norm(pa.left.image, c.Render(Eigen::Isometry3d::Identity(), sun, 5).left.image, cv::NORM_L1), 0.0)
      << "noise must depend on the seed";
}

TEST(Determinism, SoftShadowsAndRaysModeAreDeterministicToo) {
  const terrain::Terrain t = BumpyTerrain();
  RenderConfig config;
  config.shadows = ShadowMode::kRays;
  Lighting sun = testing::Sun(300, 25);
  sun.sun_angular_radius_rad = 0.01;
  const StereoRenderer a(t, testing::SmallRig(), config);
  const RenderedView v1 = a.RenderView(testing::LookDown({1.0, 0.0, 2.0}), sun, 9);
  const RenderedView v2 = a.RenderView(testing::LookDown({1.0, 0.0, 2.0}), sun, 9);
  EXPECT_EQ(cv::norm(v1.image, v2.image, cv::NORM_INF), 0.0);
}

TEST(Determinism, SunMapCacheGivesTheSameImagesWhenLightingAlternates) {
  const terrain::Terrain t = BumpyTerrain();
  const StereoRenderer r(t, testing::SmallRig(), RenderConfig{});
  const Lighting a = testing::Sun(120, 30), b = testing::Sun(250, 55);
  const Eigen::Isometry3d T = testing::LookDown({1.2, 0.1, 2.0});
  const RenderedView first = r.RenderView(T, a, 1);
  const RenderedView other = r.RenderView(T, b, 1);
  const RenderedView again = r.RenderView(T, a, 1);
  EXPECT_EQ(cv::norm(first.image, again.image, cv::NORM_INF), 0.0) << "lighting A after B must match A";
  EXPECT_GT(cv::norm(first.image, other.image, cv::NORM_L1), 0.0) << "another sun gives another image";
}

}  // namespace
}  // namespace regolith::sim
