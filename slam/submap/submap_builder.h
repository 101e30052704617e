#pragma once
// SubmapBuilder (DESIGN.md §4 slam/submap): aggregates each frame's cloud in the current
// submap's frame through T_submap_body·T_body_cam, starts a new submap when the path length
// exceeds max_path_m (7 m in the paper) or the pose uncertainty relative to the submap origin
// exceeds a bound, and adds a keyframe when translation or rotation since the last keyframe
// exceed their thresholds (and at every submap origin).
#include <memory>

#include "slam/frontend/odometry.h"
#include "slam/submap/submap.h"
#include "slam/submap/voxel_accumulator.h"

namespace regolith::slam {

struct SubmapBuilderConfig {
  double max_path_m = 7.0;                ///< close a submap beyond this path length [m]
  double max_position_sigma_m = 0.25;     ///< ... or beyond this 1σ position uncertainty [m]
  double max_rotation_sigma_rad = 0.035;  ///< ... or beyond this 1σ rotation uncertainty [rad] (2°)
  double voxel_leaf_m = 0.05;             ///< voxel filter leaf of the submap cloud [m]
  int min_voxel_frames = 2;               ///< a voxel enters the submap cloud once this many frames observe it [frames]
  double keyframe_translation_m = 0.5;    ///< new keyframe beyond this translation [m]
  double keyframe_rotation_rad = 0.1745;  ///< ... or beyond this rotation [rad] (10°)
  KeyframeConfig keyframe;                ///< ORB and bucketing of keyframes
  bool IsValid(std::string* why) const;
};

/// What AddFrame did with one frame.
struct SubmapFrameResult {
  bool accepted = false;      ///< false: frame skipped, see reason
  std::string reason;         ///< why it was skipped
  bool new_submap = false;    ///< the frame is the origin of a new submap
  bool new_keyframe = false;  ///< the frame became a keyframe
  std::shared_ptr<Submap> finished;  ///< the submap this frame closed, or null
};

class SubmapBuilder {
 public:
  /// Throws std::invalid_argument on an invalid config or calibration.
  SubmapBuilder(const SubmapBuilderConfig& config, const StereoCalibration& calib);

  SubmapFrameResult AddFrame(const DepthFrame& depth, const OdometryEstimate& odom);
  /// Closes the current submap at the end of the sequence; null if there is none.
  std::shared_ptr<Submap> Finish();
  /// The submap being built (its cloud is filled only when it is closed), or null.
  const Submap* current() const { return current_.get(); }

 private:
  void StartSubmap(const OdometryEstimate& odom);
  std::shared_ptr<Submap> Close(const std::string& reason);
  Matrix6d RelativeCov(const OdometryEstimate& odom) const;
  void AddKeyframe(const DepthFrame& depth, const Eigen::Isometry3d& T_submap_body, const Matrix6d& cov);

  SubmapBuilderConfig config_;
  StereoCalibration calib_;
  std::shared_ptr<Submap> current_;
  VoxelAccumulator voxels_;
  OdometryEstimate origin_;        ///< odometry at the current submap's origin
  OdometryEstimate last_;          ///< odometry of the last accepted frame
  Eigen::Isometry3d T_odom_last_kf_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_origin_submap_ = Eigen::Isometry3d::Identity();  ///< body → gravity aligned
  int next_submap_id_ = 0;
  int next_keyframe_id_ = 0;
};

}  // namespace regolith::slam
