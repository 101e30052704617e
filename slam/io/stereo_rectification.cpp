#include "slam/io/stereo_rectification.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace regolith::slam::io {

struct StereoRectifier::Maps {
  cv::Mat map_x[2], map_y[2];  ///< per camera (0 = left), CV_32FC1
};

namespace {

bool AlreadyRectified(const EurocCamera& c0, const EurocCamera& c1, const Eigen::Isometry3d& T_c0_c1) {
  auto zero = [](const std::vector<double>& d) {
    for (double v : d) if (v != 0.0) return false;
    return true;
  };
  const double b = T_c0_c1.translation().x();
  return zero(c0.distortion) && zero(c1.distortion) &&
         (c0.intrinsics - c1.intrinsics).norm() <= 1e-9 * c0.intrinsics.norm() &&
         (T_c0_c1.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-9 && b > 0.0 &&
         T_c0_c1.translation().tail<2>().norm() < 1e-9 * b;
}

cv::Mat CameraMatrix(const EurocCamera& c) {
  return (cv::Mat_<double>(3, 3) << c.intrinsics[0], 0, c.intrinsics[2], 0, c.intrinsics[1],
          c.intrinsics[3], 0, 0, 1);
}

Eigen::Matrix3d ToEigen3(const cv::Mat& m) {
  Eigen::Matrix3d e;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) e(r, c) = m.at<double>(r, c);
  }
  return e;
}

}  // namespace

StereoRectifier::StereoRectifier(const EurocCamera& c0, const EurocCamera& c1, const Eigen::Isometry3d& T_body_imu) {
  // Body = IMU frame, as in EuRoC (its imu0 T_BS is the identity, but do not rely on it).
  const Eigen::Isometry3d T_imu_cam0 = T_body_imu.inverse() * c0.T_body_cam;
  const Eigen::Isometry3d T_c0_c1 = c0.T_body_cam.inverse() * c1.T_body_cam;
  StereoCalibration& cal = calibration_;
  cal.width = c0.width;
  cal.height = c0.height;
  if (AlreadyRectified(c0, c1, T_c0_c1)) {
    cal.K << c0.intrinsics[0], 0, c0.intrinsics[2], 0, c0.intrinsics[1], c0.intrinsics[3], 0, 0, 1;
    cal.baseline_m = T_c0_c1.translation().x();
    cal.T_body_cam = T_imu_cam0;
    return;
  }
  const Eigen::Isometry3d T_c1_c0 = T_c0_c1.inverse();
  cv::Mat R(3, 3, CV_64F), T(3, 1, CV_64F), R1, R2, P1, P2, Q;
  for (int r = 0; r < 3; ++r) {
    T.at<double>(r) = T_c1_c0.translation()[r];
    for (int c = 0; c < 3; ++c) R.at<double>(r, c) = T_c1_c0.linear()(r, c);
  }
  const cv::Size size(c0.width, c0.height);
  maps_ = std::make_unique<Maps>();
  try {
    cv::stereoRectify(CameraMatrix(c0), c0.distortion, CameraMatrix(c1), c1.distortion, size, R, T, R1, R2, P1, P2,
                      Q, cv::CALIB_ZERO_DISPARITY, 0);
    cv::initUndistortRectifyMap(CameraMatrix(c0), c0.distortion, R1, P1, size, CV_32FC1, maps_->map_x[0],
                                maps_->map_y[0]);
    cv::initUndistortRectifyMap(CameraMatrix(c1), c1.distortion, R2, P2, size, CV_32FC1, maps_->map_x[1],
                                maps_->map_y[1]);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("stereo rectification failed: " + e.err + " (" + e.func + ")");
  }
  cal.K = ToEigen3(P1.colRange(0, 3));
  cal.baseline_m = -P2.at<double>(0, 3) / P2.at<double>(0, 0);
  Eigen::Isometry3d T_cam0_rect = Eigen::Isometry3d::Identity();
  T_cam0_rect.linear() = ToEigen3(R1).transpose();  // p_rect = R1 p_cam0, so p_cam0 = R1ᵀ p_rect
  cal.T_body_cam = T_imu_cam0 * T_cam0_rect;
}

StereoRectifier::~StereoRectifier() = default;
StereoRectifier::StereoRectifier(StereoRectifier&&) noexcept = default;
StereoRectifier& StereoRectifier::operator=(StereoRectifier&&) noexcept = default;

cv::Mat StereoRectifier::Rectify(int cam, const cv::Mat& raw) const {
  if (!maps_) return raw;
  if (cam < 0 || cam > 1) throw std::invalid_argument("StereoRectifier::Rectify: camera must be 0 or 1");
  cv::Mat rectified;
  cv::remap(raw, rectified, maps_->map_x[cam], maps_->map_y[cam], cv::INTER_LINEAR);
  return rectified;
}

}  // namespace regolith::slam::io
