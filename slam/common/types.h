#pragma once
// Plain input types of the SLAM core, filled by the scenarios adapter or a dataset reader,
// as a ROS node would on the rover. No simulator types here (DESIGN.md §2).
#include <opencv2/core.hpp>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>

namespace regolith::slam {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct StereoFrame {
  int64_t t_ns = 0;
  cv::Mat left;   ///< CV_8UC1, rectified
  cv::Mat right;  ///< CV_8UC1, rectified
};

struct ImuSample {
  int64_t t_ns = 0;
  Eigen::Vector3d gyro;   ///< [rad/s], body frame
  Eigen::Vector3d accel;  ///< specific force [m/s²], body frame
};

struct StereoCalibration {
  int width = 0;                 ///< [px]
  int height = 0;                ///< [px]
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();  ///< rectified left intrinsics [px]
  double baseline_m = 0.0;       ///< [m]
  Eigen::Isometry3d T_body_cam = Eigen::Isometry3d::Identity();  ///< left camera in the body
  double fx() const { return K(0, 0); }
  double fy() const { return K(1, 1); }
  double cx() const { return K(0, 2); }
  double cy() const { return K(1, 2); }
  bool IsValid(std::string* why) const;
};

}  // namespace regolith::slam
