// Optics and exposure of the sensor model (issue 14): the lens PSF conserves energy and has its
// MTF50, vignetting is 1 on the axis and symmetric, motion blur has the analytic length of a pan,
// auto-exposure follows the meter with its time constant, and a blurred render keeps the exact
// mid-exposure depth and semantics.
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_util.h"
#include "sim/render/exposure.h"
#include "sim/render/motion_blur.h"
#include "sim/render/renderer.h"
#include "sim/render/sensor.h"

namespace regolith::sim {
namespace {

PinholeCamera Camera(int w = 200, int h = 150, double f = 580.0) {
  PinholeCamera cam;
  cam.width = w;
  cam.height = h;
  cam.fx = cam.fy = f;
  cam.cx = 0.5 * (w - 1);
  cam.cy = 0.5 * (h - 1);
  return cam;
}

TEST(Optics, PsfConservesEnergyAndHasTheConfiguredMtf50) {
  SensorConfig sc;
  sc.mtf50_cycles_px = 0.3;
  const PinholeCamera cam = Camera();
  const SensorModel sensor(sc, cam);
  cv::Mat point(cam.height, cam.width, CV_32FC1, cv::Scalar(0));
  point.at<float>(75, 100) = 1.0f;
  const cv::Mat spread = sensor.ApplyOptics(point);
  EXPECT_NEAR(cv::sum(spread)[0], 1.0, 1e-5) << "a point source keeps its energy";
  EXPECT_LT(spread.at<float>(75, 100), 0.5f) << "and is spread";
  // A sinusoid at the MTF50 frequency keeps half its amplitude (fit over interior columns).
  const double f50 = sc.mtf50_cycles_px;
  cv::Mat wave(cam.height, cam.width, CV_32FC1);
  for (int v = 0; v < wave.rows; ++v)
    for (int u = 0; u < wave.cols; ++u) wave.at<float>(v, u) = static_cast<float>(1.0 + std::cos(2 * M_PI * f50 * u));
  const cv::Mat blurred = sensor.ApplyOptics(wave);
  double c = 0.0, s = 0.0, n = 0.0;
  for (int u = 20; u < cam.width - 20; ++u) {
    const double x = blurred.at<float>(75, u) - 1.0;
    c += x * std::cos(2 * M_PI * f50 * u);
    s += x * std::sin(2 * M_PI * f50 * u);
    n += 1.0;
  }
  EXPECT_NEAR(2.0 * std::hypot(c, s) / n, 0.5, 0.04) << "MTF at MTF50";
  sc.mtf50_cycles_px = 0.0;
  EXPECT_EQ(cv::norm(SensorModel(sc, cam).ApplyOptics(point), point, cv::NORM_INF), 0.0) << "0 = perfect optics";
}

TEST(Optics, VignettingIsOneOnTheAxisSymmetricAndCos4) {
  SensorConfig sc;
  sc.vignetting = 1.0;
  const PinholeCamera cam = Camera();
  const SensorModel sensor(sc, cam);
  EXPECT_FLOAT_EQ(sensor.Vignetting(cam.cx, cam.cy), 1.0f);
  for (double du : {13.0, 60.0, 99.5})
    for (double dv : {7.0, 40.0, 74.5}) {
      const float a = sensor.Vignetting(cam.cx + du, cam.cy + dv);
      EXPECT_FLOAT_EQ(a, sensor.Vignetting(cam.cx - du, cam.cy + dv)) << du << "," << dv;
      EXPECT_FLOAT_EQ(a, sensor.Vignetting(cam.cx + du, cam.cy - dv)) << du << "," << dv;
      EXPECT_FLOAT_EQ(a, sensor.Vignetting(cam.cx - du, cam.cy - dv)) << du << "," << dv;
      const double cos_theta = 1.0 / std::sqrt(1.0 + (du * du + dv * dv) / (cam.fx * cam.fx));
      EXPECT_NEAR(a, std::pow(cos_theta, 4), 1e-6) << "cos^4 of the field angle";
    }
  // In the exposed image: a uniform radiance gives a centre brighter than the corners.
  sc.noise = false;
  sc.auto_exposure = false;
  sc.gamma = 1.0;
  sc.mtf50_cycles_px = 0.0;
  const cv::Mat img = SensorModel(sc, cam).Expose(cv::Mat(cam.height, cam.width, CV_32FC1, cv::Scalar(0.5)), 1e4, 1);
  EXPECT_GT(img.at<uint8_t>(75, 100), img.at<uint8_t>(0, 0));
  EXPECT_EQ(img.at<uint8_t>(0, 0), img.at<uint8_t>(cam.height - 1, cam.width - 1));
}

/// Poses T_cam_mid_cam_k of a camera panning (yaw about its y axis) at rate over the exposure.
std::vector<Eigen::Isometry3d> Pan(double rate_rps, double exposure_s, int n) {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < n; ++k) {
    const double t = exposure_s * (static_cast<double>(k) / (n - 1) - 0.5);
    poses.emplace_back(Eigen::AngleAxisd(rate_rps * t, Eigen::Vector3d::UnitY()));
  }
  return poses;
}

TEST(MotionBlur, LengthMatchesTheAnalyticImageMotionOfAPan) {
  const PinholeCamera cam = Camera();
  cv::Mat radiance(cam.height, cam.width, CV_32FC1, cv::Scalar(0));
  radiance.col(100).setTo(1.0f);  // a vertical line through the centre
  const cv::Mat depth(cam.height, cam.width, CV_32FC1, cv::Scalar(5.0f));
  const double rate = 0.5, exposure = 0.02;  // 0.5 rad/s for 20 ms: f·ω·T = 5.8 px
  const double expected = cam.fx * rate * exposure;
  MotionBlurStats stats;
  const cv::Mat blurred = MotionBlur(radiance, depth, cam, Pan(rate, exposure, 5), 64, &stats);
  EXPECT_NEAR(stats.max_blur_px, expected, 0.05 * expected) << "longest image path";
  // The line becomes a box of width f·ω·T: variance L²/12, plus 1/6 px² of bilinear sampling.
  double sum = 0.0, mean = 0.0, var = 0.0;
  for (int u = 0; u < cam.width; ++u) sum += blurred.at<float>(75, u);
  for (int u = 0; u < cam.width; ++u) mean += u * blurred.at<float>(75, u) / sum;
  for (int u = 0; u < cam.width; ++u) var += (u - mean) * (u - mean) * blurred.at<float>(75, u) / sum;
  EXPECT_NEAR(sum, 1.0, 0.02) << "blur moves energy, it does not create it";
  EXPECT_NEAR(mean, 100.0, 0.1) << "symmetric about the mid-exposure position";
  EXPECT_NEAR(std::sqrt(var), std::sqrt(expected * expected / 12.0 + 1.0 / 6.0), 0.08) << "blur width";
  // Twice the exposure, twice the length; no motion, no blur.
  MotionBlur(radiance, depth, cam, Pan(rate, 2 * exposure, 5), 64, &stats);
  EXPECT_NEAR(stats.max_blur_px, 2 * expected, 0.1 * expected);
  EXPECT_EQ(cv::norm(MotionBlur(radiance, depth, cam, Pan(0.0, exposure, 5), 64), radiance, cv::NORM_INF), 0.0);
}

TEST(AutoExposure, FollowsTheMeterWithItsTimeConstant) {
  AutoExposure ae(0.5);
  EXPECT_EQ(ae.exposure_s(), 0.0) << "unset before the first frame";
  ae.Update(0.004, 0.1);
  EXPECT_DOUBLE_EQ(ae.exposure_s(), 0.004) << "settled on the first frame's meter";
  // The scene gets 4x brighter: the metered exposure drops to 1 ms; log exposure decays with τ.
  for (int k = 1; k <= 10; ++k) {
    ae.Update(0.001, 0.1);
    const double expected = 0.004 * std::pow(0.25, 1.0 - std::exp(-0.1 * k / 0.5));
    EXPECT_NEAR(ae.exposure_s(), expected, 1e-12) << "frame " << k;
  }
  AutoExposure instant(0.0);
  instant.Update(0.004, 0.1);
  instant.Update(0.001, 0.1);
  EXPECT_DOUBLE_EQ(instant.exposure_s(), 0.001);
}

TEST(MotionBlur, BlurredRenderKeepsTheMidExposureDepthAndSemantics) {
  terrain::Terrain t = testing::MakeTerrain(10.0, 0.05, [](double x, double /*y*/) { return 0.05 * std::sin(2 * x); });
  terrain::AlbedoConfig ac;
  t.albedo = terrain::AlbedoField(ac, 5);
  RenderConfig config;
  config.sensor.noise = false;
  const StereoRenderer renderer(t, testing::SmallRig(), config);
  const Lighting sun = testing::Sun(120, 40);
  Eigen::Isometry3d T_mid = Eigen::Isometry3d::Identity();
  T_mid.translation() = Eigen::Vector3d(-2.0, 0.0, 0.3);
  FrameExposure exposure;
  exposure.exposure_s = 0.01;
  for (int k = 0; k < 5; ++k)  // turning at 1 rad/s about the body z axis over 10 ms
    exposure.T_world_body_during.push_back(
        T_mid * Eigen::Isometry3d(Eigen::AngleAxisd(1.0 * 0.01 * (k / 4.0 - 0.5), Eigen::Vector3d::UnitZ())));
  const StereoPair still = renderer.Render(T_mid, FrameExposure{0.01, {}}, sun, 0);
  const StereoPair moving = renderer.Render(T_mid, exposure, sun, 0);
  EXPECT_EQ(cv::norm(still.left.depth, moving.left.depth, cv::NORM_INF), 0.0) << "depth of the mid pose";
  EXPECT_EQ(cv::norm(still.left.semantic, moving.left.semantic, cv::NORM_INF), 0.0);
  EXPECT_TRUE(still.T_world_left.isApprox(moving.T_world_left));
  EXPECT_DOUBLE_EQ(moving.exposure_s, 0.01);
  EXPECT_GT(cv::norm(still.left.image, moving.left.image, cv::NORM_L1), 0.0) << "the image is blurred";
}

}  // namespace
}  // namespace regolith::sim
