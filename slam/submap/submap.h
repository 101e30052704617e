#pragma once
// A submap (DESIGN.md §4 slam/submap, paper §III): a gravity-aligned local frame whose origin
// is the body pose at creation, the aggregated cloud in that frame and its visual keyframes.
#include <memory>
#include <string>
#include <vector>

#include "slam/common/se3.h"
#include "slam/frontend/stereo_depth.h"
#include "slam/submap/keyframe.h"

namespace regolith::slam {

/// The body pose of one frame that contributed to the submap.
struct SubmapFramePose {
  int64_t t_ns = 0;
  Eigen::Isometry3d T_submap_body = Eigen::Isometry3d::Identity();
};

struct Submap {
  int id = -1;  ///< increasing from 0
  /// Submap origin from the odometry at creation (odometry frame = world at the start; the
  /// pose graph corrects it). Gravity aligned: z is up, x is the body x projected horizontal.
  Eigen::Isometry3d T_world_submap = Eigen::Isometry3d::Identity();
  Matrix6d cov_world_submap = Matrix6d::Zero();  ///< odometry Σ of the origin (right perturbation)
  /// Odometry edge T_prev_this from the previous submap's origin to this one, with Σ of the
  /// motion in between only (se3.h convention); identity and zero for the first submap.
  UncertainPose T_prev_this;
  Cloud::Ptr cloud;                  ///< voxel-filtered points in the submap frame [m]
  std::vector<Keyframe> keyframes;   ///< in time order; the first is at the submap origin
  std::vector<SubmapFramePose> frames;  ///< every frame added, in time order
  int64_t first_t_ns = 0;            ///< first frame [ns]
  int64_t last_t_ns = 0;             ///< last frame [ns]
  double path_length_m = 0.0;        ///< odometry path length from the origin to the last frame [m]
  Matrix6d cov_submap_last = Matrix6d::Zero();  ///< Σ of T_submap_body at the last frame
  std::string close_reason;          ///< which threshold closed it ("path_length", ...)
};

using SubmapPtr = std::shared_ptr<const Submap>;

}  // namespace regolith::slam
