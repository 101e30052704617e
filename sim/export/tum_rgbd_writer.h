#pragma once
// TUM RGB-D layout (vision.in.tum.de/data/datasets/rgbd-dataset/file_formats), as read by the
// RGB-D modes of ORB-SLAM2/3 and RTAB-Map (the paper ran both on SGM depth):
//   DIR/rgb/<t>.png        the left image (8-bit grey; the rig has no colour camera)
//   DIR/depth/<t>.png      16-bit z-depth, 5000 per metre, 0 = no depth (beyond 13.1 m too)
//   DIR/rgb.txt, depth.txt "timestamp filename" with t in seconds, '#' header lines
//   DIR/associations.txt   "t rgb/<t>.png t depth/<t>.png" (rgb and depth share the stamp)
//   DIR/groundtruth.txt    "t tx ty tz qx qy qz qw": the left camera (optical frame) in the world
//   DIR/orbslam2_rgbd.yaml ORB-SLAM2 RGB-D settings (pinhole, DepthMapFactor 5000)
// The images are the rectified left camera's: a rig with lens distortion is refused (no
// distortion model is read next to depth by those tools).
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "sim/render/camera.h"

namespace regolith::sim {

/// Depth PNG units: TUM RGB-D stores depth × 5000 in 16 bits.
inline constexpr double kTumDepthPerMetre = 5000.0;

/// CV_16UC1 TUM depth of a CV_32FC1 z-depth [m]: round(z · 5000), 0 where z ≤ 0, non-finite or
/// beyond 65535 / 5000 m.
cv::Mat TumDepthImage(const cv::Mat& depth_m);

class TumRgbdWriter {
 public:
  /// Creates `dir` (rgb/, depth/), the lists and the settings; throws naming the path on failure,
  /// and std::invalid_argument for a rig with lens distortion.
  TumRgbdWriter(const std::string& dir, const StereoRigConfig& rig, double rate_hz);
  /// One frame: the left image (CV_8UC1), its z-depth [m] (CV_32FC1, same size) and the left
  /// camera pose at the frame's stamp.
  void AddFrame(int64_t t_ns, const cv::Mat& left, const cv::Mat& depth_m, const Eigen::Isometry3d& T_world_left);
  /// Writes groundtruth.txt (call once, after the last frame).
  void WriteGroundTruth() const;
  int frames() const { return static_cast<int>(t_ns_.size()); }

 private:
  std::string dir_;
  std::ofstream rgb_txt_, depth_txt_, associations_txt_;
  std::vector<int64_t> t_ns_;
  std::vector<Eigen::Isometry3d> T_world_left_;
};

}  // namespace regolith::sim
