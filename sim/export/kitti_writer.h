#pragma once
// KITTI odometry layout (as read by ORB-SLAM's stereo_kitti and most odometry benchmarks):
//   DIR/image_0/000000.png (left), image_1/ (right), times.txt [s],
//   calib.txt: P0..P3 (3x4 projection matrices of the rectified cameras) and Tr,
//   poses.txt: left camera pose in the first left camera's frame, 3x4 row-major per line.
// The rig has no colour cameras: P2 = P0 and P3 = P1. Tr maps body (IMU) points into cam0
// (KITTI's Tr maps velodyne into cam0; here the body plays that role).
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <fstream>
#include <string>

#include "sim/render/camera.h"

namespace regolith::sim {

/// The calib.txt text: P0 = K [I | 0], P1 = K [I | (-b, 0, 0)], P2 = P0, P3 = P1, Tr = T_cam0_body.
/// Throws std::invalid_argument if the rig has lens distortion (KITTI has no distortion model).
std::string KittiCalibText(const StereoRigConfig& rig);

class KittiWriter {
 public:
  /// Creates `dir` (image_0, image_1) and writes calib.txt; throws naming the path on failure,
  /// and for a rig with lens distortion (see KittiCalibText).
  KittiWriter(const std::string& dir, const StereoRigConfig& rig);
  void AddStereoFrame(int64_t t_ns, const cv::Mat& left, const cv::Mat& right,
                      const Eigen::Isometry3d& T_world_left);
  /// Same, but links (or copies) already written PNGs instead of encoding the images again.
  void LinkStereoFrame(int64_t t_ns, const std::string& left_png, const std::string& right_png,
                       const Eigen::Isometry3d& T_world_left);
  int frames() const { return index_; }

 private:
  void AppendTimeAndPose(int64_t t_ns, const Eigen::Isometry3d& T_world_left);
  std::string ImagePath(int cam) const;
  std::string dir_;
  std::ofstream times_;
  std::ofstream poses_;
  Eigen::Isometry3d T_first_world_ = Eigen::Isometry3d::Identity();
  int index_ = 0;
};

}  // namespace regolith::sim
