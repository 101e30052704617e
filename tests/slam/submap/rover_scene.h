#pragma once
// Test helper: a rover with the default mast camera (1 m up, tilted 20° down, looking along
// body x) driving over a textured ground plane z = 0; frames with exact depth and disparity.
#include <cmath>
#include <vector>

#include "slam/frontend/stereo_depth.h"
#include "tests/slam/frontend/synthetic_stereo.h"

namespace regolith::slam::testing {

inline StereoCalibration MastCalibration(double scale) {
  StereoCalibration calib = MakeCalibration(scale);
  const double tilt = 20.0 * M_PI / 180.0;
  Eigen::Matrix3d R_body_cam;  // columns: camera x (right), y (down), z (forward) in the body
  R_body_cam.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  R_body_cam.col(2) = Eigen::Vector3d(std::cos(tilt), 0.0, -std::sin(tilt));
  R_body_cam.col(1) = R_body_cam.col(2).cross(R_body_cam.col(0));
  calib.T_body_cam.linear() = R_body_cam;
  calib.T_body_cam.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  return calib;
}

inline TexturedPlane Ground() {
  static const cv::Mat texture = MakeTexture(1024, 5);  // 10 m period at 1 cm texels
  return {Eigen::Vector3d::UnitZ(), 0.0, 0.01, texture};
}

inline Eigen::Isometry3d BodyPose(double x, double y, double yaw, double roll = 0.0, double pitch = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

/// Depth frame from the exact depth of the left view (disparity f·b/z), no SGM: fast and exact.
inline DepthFrame ExactDepthFrame(const TexturedPlane& ground, const Eigen::Isometry3d& T_world_body,
                                  const StereoCalibration& calib, int64_t t_ns,
                                  const StereoDepthConfig& config = {}) {
  const PlaneView view = RenderPlane(ground, T_world_body * calib.T_body_cam, calib);
  DepthFrame frame;
  frame.t_ns = t_ns;
  frame.left = view.image;
  frame.disparity_px = cv::Mat(view.depth_m.size(), CV_32F);
  const float fb = static_cast<float>(calib.fx() * calib.baseline_m);
  for (int v = 0; v < view.depth_m.rows; ++v)
    for (int u = 0; u < view.depth_m.cols; ++u) {
      const float z = view.depth_m.at<float>(v, u);
      frame.disparity_px.at<float>(v, u) = z > 0.0f ? fb / z : -1.0f;
    }
  frame.cloud_cam = DepthToCloud(view.depth_m, view.image, calib, config);
  return frame;
}

}  // namespace regolith::slam::testing
