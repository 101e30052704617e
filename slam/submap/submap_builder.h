#pragma once
// SubmapBuilder (DESIGN.md §4 slam/submap): aggregates each frame's cloud in the current
// submap's frame through T_submap_body·T_body_cam, starts a new submap when the path length
// exceeds max_path_m (7 m in the paper) or the pose uncertainty relative to the submap origin
// exceeds a bound, or after a tracking loss (OdometryEstimate::reinitialized), and adds a keyframe when translation or rotation since the last keyframe
// exceed their thresholds (and at every submap origin).
#include <memory>

#include "slam/frontend/odometry.h"
#include "slam/submap/submap.h"
#include "slam/submap/voxel_accumulator.h"

namespace regolith::slam {

struct SubmapBuilderConfig {
  double max_path_m = 7.0;                ///< close a submap beyond this path length [m]
  double max_position_sigma_m = 0.25;     ///< ... or beyond this 1σ position uncertainty [m]
  double max_rotation_sigma_rad = config::DegToRad(2.0);  ///< ... or beyond this 1σ rotation uncertainty [rad]
  double voxel_leaf_m = 0.05;             ///< voxel filter leaf of the submap cloud [m]
  int min_voxel_frames = 2;               ///< a voxel enters the submap cloud once this many frames observe it [frames]
  double keyframe_translation_m = 0.5;    ///< new keyframe beyond this translation [m]
  double keyframe_rotation_rad = config::DegToRad(10.0);  ///< ... or beyond this rotation [rad]
  KeyframeConfig keyframe;                ///< ORB and bucketing of keyframes
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Num("max_path_m", max_path_m, "m", Bound::Positive(), "close a submap beyond this path length");
    v.Num("max_position_sigma_m", max_position_sigma_m, "m", Bound::Positive(), "... or beyond this 1σ position uncertainty");
    v.Angle("max_rotation_sigma_deg", max_rotation_sigma_rad, Bound::OpenClosed(0, 180), "... or beyond this 1σ rotation uncertainty");
    v.Num("voxel_leaf_m", voxel_leaf_m, "m", Bound::Positive(), "voxel filter leaf of the submap cloud");
    v.Num("min_voxel_frames", min_voxel_frames, "frames", Bound::Closed(1, 1000), "a voxel enters the submap cloud once this many frames observe it");
    v.Num("keyframe_translation_m", keyframe_translation_m, "m", Bound::Positive(), "new keyframe beyond this translation");
    v.Angle("keyframe_rotation_deg", keyframe_rotation_rad, Bound::OpenClosed(0, 180), "... or beyond this rotation");
    v.Sub("keyframe", keyframe);
  }
  bool IsValid(std::string* why) const { return config::Validate(*this, why); }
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

  /// `odom` is the estimate `odometry` returned for this frame; the covariance of the motion
  /// since the submap origin comes from odometry.MotionSince (T_prev_this, cov_submap_kf,
  /// the uncertainty trigger). A non-finite or indefinite covariance skips the frame with the
  /// reason: it is never repaired.
  SubmapFrameResult AddFrame(const DepthFrame& depth, const OdometryEstimate& odom, const Odometry& odometry);
  /// Closes the current submap at the end of the sequence; null if there is none.
  std::shared_ptr<Submap> Finish();
  /// The submap being built (its cloud is filled only when it is closed), or null.
  const Submap* current() const { return current_.get(); }

 private:
  void StartSubmap(const OdometryEstimate& odom);
  std::shared_ptr<Submap> Close(const std::string& reason);
  std::string CheckInput(const DepthFrame& depth, const OdometryEstimate& odom) const;
  std::string CloseTrigger(double step_m, const Matrix6d& cov_rel) const;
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
