// Rectification of a distorted, rotated stereo rig (issue 13 "Calibration and rectification"):
// body-frame points projected through the rectified calibration land, in both rectified images,
// on the raw pixels the real (distorted, rotated) cameras see them at, on equal rows and at the
// disparity f·b/z; and the rectified camera points where the two raw cameras point on average.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "slam/io/stereo_rectification.h"

namespace regolith::slam::io {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Body x forward, y left, z up; cam0 tilted 20° down; cam1 0.1 m to the right of cam0, pitched
// 3° and yawed 1.5° against it, different intrinsics and strong radial-tangential distortion.
std::pair<EurocCamera, EurocCamera> DistortedRotatedRig() {
  Eigen::Matrix3d R_body_level;  // columns: camera x (right), y (down), z (forward) in the body
  R_body_level << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  EurocCamera c0, c1;
  c0.width = c1.width = 320;
  c0.height = c1.height = 240;
  c0.intrinsics << 260.0, 262.0, 158.0, 121.0;
  c1.intrinsics << 255.0, 256.0, 163.0, 118.0;
  c0.distortion = {-0.28, 0.07, 2e-4, -1e-4};
  c1.distortion = {-0.25, 0.06, -3e-4, 2e-4};
  c0.T_body_cam.linear() = R_body_level * Eigen::AngleAxisd(-20.0 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  c0.T_body_cam.translation() = Eigen::Vector3d(0.05, 0.05, 1.0);
  Eigen::Isometry3d T_c0_c1 = Eigen::Isometry3d::Identity();
  T_c0_c1.linear() = (Eigen::AngleAxisd(3.0 * kDeg, Eigen::Vector3d::UnitX()) *
                      Eigen::AngleAxisd(1.5 * kDeg, Eigen::Vector3d::UnitY())).toRotationMatrix();
  T_c0_c1.translation() = Eigen::Vector3d(0.10, 0.0015, 0.0);
  c1.T_body_cam = c0.T_body_cam * T_c0_c1;
  return {c0, c1};
}

/// Raw (distorted) pixel of p_cam in camera c, by OpenCV's own projection model.
Eigen::Vector2d RawPixel(const EurocCamera& c, const Eigen::Vector3d& p_cam) {
  const cv::Mat K = (cv::Mat_<double>(3, 3) << c.intrinsics[0], 0, c.intrinsics[2], 0, c.intrinsics[1],
                     c.intrinsics[3], 0, 0, 1);
  std::vector<cv::Point3d> in = {{p_cam.x(), p_cam.y(), p_cam.z()}};
  std::vector<cv::Point2d> out;
  cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, c.distortion, out);
  return {out[0].x, out[0].y};
}

/// Bilinear sample of a CV_32F image at (u, v).
double Sample(const cv::Mat& image, double u, double v) {
  cv::Mat out;
  cv::getRectSubPix(image, cv::Size(1, 1), cv::Point2f(static_cast<float>(u), static_cast<float>(v)), out, CV_32F);
  return out.at<float>(0, 0);
}

TEST(StereoRectification, BodyPointsLandOnTheirRawPixelsOnEqualRowsAtTheRightDisparity) {
  const auto [c0, c1] = DistortedRotatedRig();
  const StereoRectifier rectifier(c0, c1, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(rectifier.remaps());
  const StereoCalibration& cal = rectifier.calibration();
  // Coordinate images: rectified pixel -> the raw pixel it was sampled from (remap is linear in u, v).
  cv::Mat raw_u(c0.height, c0.width, CV_32F), raw_v(c0.height, c0.width, CV_32F);
  for (int v = 0; v < raw_u.rows; ++v)
    for (int u = 0; u < raw_u.cols; ++u) raw_u.at<float>(v, u) = u, raw_v.at<float>(v, u) = v;
  const cv::Mat map_u[2] = {rectifier.Rectify(0, raw_u), rectifier.Rectify(1, raw_u)};
  const cv::Mat map_v[2] = {rectifier.Rectify(0, raw_v), rectifier.Rectify(1, raw_v)};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(2.0, 6.0), y(-1.5, 1.5), z(-0.2, 0.6);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p_body(x(rng), y(rng), z(rng));
    const Eigen::Vector3d p_rect = cal.T_body_cam.inverse() * p_body;
    const double u_left = cal.fx() * p_rect.x() / p_rect.z() + cal.cx();
    const double v_row = cal.fy() * p_rect.y() / p_rect.z() + cal.cy();
    const double u_right = u_left - cal.fx() * cal.baseline_m / p_rect.z();  // same row, d = f·b/z
    if (u_right < 20 || u_left > c0.width - 20 || v_row < 20 || v_row > c0.height - 20) continue;
    const Eigen::Vector2d raw0 = RawPixel(c0, c0.T_body_cam.inverse() * p_body);
    const Eigen::Vector2d raw1 = RawPixel(c1, c1.T_body_cam.inverse() * p_body);
    const Eigen::Vector2d via0(Sample(map_u[0], u_left, v_row), Sample(map_v[0], u_left, v_row));
    const Eigen::Vector2d via1(Sample(map_u[1], u_right, v_row), Sample(map_v[1], u_right, v_row));
    EXPECT_LT((via0 - raw0).norm(), 0.05) << "left: body point " << p_body.transpose() << " rectified at ("
                                          << u_left << ", " << v_row << ") comes from raw " << via0.transpose()
                                          << ", the camera sees it at " << raw0.transpose();
    EXPECT_LT((via1 - raw1).norm(), 0.05) << "right: body point " << p_body.transpose() << " rectified at ("
                                          << u_right << ", " << v_row << ") comes from raw " << via1.transpose()
                                          << ", the camera sees it at " << raw1.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 100) << "most sampled points must be inside both rectified images";
}

TEST(StereoRectification, RectifiedCameraTiltIsBetweenTheRawCamerasAndXIsTheBaseline) {
  const auto [c0, c1] = DistortedRotatedRig();
  const StereoRectifier rectifier(c0, c1, Eigen::Isometry3d::Identity());
  const Eigen::Vector3d z_rect = rectifier.calibration().T_body_cam.linear().col(2);
  const Eigen::Vector3d z0 = c0.T_body_cam.linear().col(2), z1 = c1.T_body_cam.linear().col(2);
  auto tilt_deg = [](const Eigen::Vector3d& axis) { return std::asin(-axis.z()) / kDeg; };  // below horizontal
  const double between_deg = std::acos(std::clamp(z0.dot(z1), -1.0, 1.0)) / kDeg;
  ASSERT_GT(between_deg, 2.5) << "the fixture's cameras must point in visibly different directions";
  // stereoRectify turns each camera half-way towards the other (then about the optical axis and
  // the vertical to put the baseline on x): the rectified tilt is the mean of the two tilts, and
  // the rectified x axis is the baseline.
  const Eigen::Vector3d baseline = (c1.T_body_cam.translation() - c0.T_body_cam.translation()).normalized();
  const Eigen::Vector3d x_rect = rectifier.calibration().T_body_cam.linear().col(0);
  EXPECT_LT(std::acos(std::clamp(x_rect.dot(baseline), -1.0, 1.0)) / kDeg, 0.01) << "rectified x is the baseline";
  EXPECT_NEAR(tilt_deg(z_rect), 0.5 * (tilt_deg(z0) + tilt_deg(z1)), 0.2)
      << "rectified tilt vs cam0's " << tilt_deg(z0) << " deg and cam1's " << tilt_deg(z1) << " deg";
  EXPECT_NEAR(rectifier.calibration().T_body_cam.translation().x(), c0.T_body_cam.translation().x(), 1e-12)
      << "the rectified left camera has cam0's centre";
}

TEST(StereoRectification, RectifiedPairIsPassedThrough) {
  EurocCamera c0;
  c0.width = 64;
  c0.height = 48;
  c0.intrinsics << 50, 50, 31.5, 23.5;
  c0.distortion = {0, 0, 0, 0};
  EurocCamera c1 = c0;
  c1.T_body_cam.translation().x() = 0.1;
  const StereoRectifier rectifier(c0, c1, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(rectifier.remaps());
  EXPECT_NEAR(rectifier.calibration().baseline_m, 0.1, 1e-12);
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(7));
  EXPECT_EQ(rectifier.Rectify(1, image).data, image.data) << "no copy, no remap";
}

}  // namespace
}  // namespace regolith::slam::io
