#pragma once
// Pose-accuracy metrics against ground truth, as in the paper's tables (DESIGN.md §4 metrics/).
#include <Eigen/Geometry>
#include <vector>

#include "slam/common/types.h"

namespace regolith::slam {

/// Error of one estimated pose: T_err = T_est · T_gt⁻¹.
struct PoseError {
  double position_m = 0.0;   ///< ‖t_err‖ [m]
  double z_m = 0.0;          ///< |t_err.z| [m]
  double angle_rad = 0.0;    ///< arccos((tr R_err − 1)/2) [rad]
};

PoseError ComputePoseError(const Eigen::Isometry3d& T_world_est, const Eigen::Isometry3d& T_world_gt);

struct PoseErrorRmse {
  double position_m = 0.0;
  double z_m = 0.0;
  double angle_rad = 0.0;
  int count = 0;
};

/// RMSE over per-pose errors (e.g. every submap origin). Sizes must match.
PoseErrorRmse ComputeRmse(const std::vector<Eigen::Isometry3d>& T_world_est,
                          const std::vector<Eigen::Isometry3d>& T_world_gt);

/// Closed-form rigid alignment (Horn 1987 / Umeyama without scale) of estimated positions
/// onto ground truth: returns T_gt_est minimising Σ‖p_gt − T·p_est‖².
Eigen::Isometry3d AlignRigid(const std::vector<Eigen::Vector3d>& p_est,
                             const std::vector<Eigen::Vector3d>& p_gt);

/// Absolute trajectory error: RMSE of positions after rigid alignment [m].
double AteRmse(const std::vector<Eigen::Isometry3d>& T_world_est,
               const std::vector<Eigen::Isometry3d>& T_world_gt);

struct RpeResult {
  double translation_rmse_m = 0.0;
  double rotation_rmse_rad = 0.0;
  int count = 0;
};

/// Relative pose error over index offset `delta` (pose i to i+delta).
RpeResult Rpe(const std::vector<Eigen::Isometry3d>& T_world_est,
              const std::vector<Eigen::Isometry3d>& T_world_gt, int delta);
/// Relative pose error over a ground-truth path length: from every pose i to the first pose j
/// whose ground-truth path length from i reaches distance_m (pairs that never reach it are
/// left out). E = (T_gt,i⁻¹ T_gt,j)⁻¹ (T_est,i⁻¹ T_est,j).
RpeResult RpeOverDistance(const std::vector<Eigen::Isometry3d>& T_world_est,
                          const std::vector<Eigen::Isometry3d>& T_world_gt, double distance_m);

/// Odometry drift over a ground-truth path length, the way VIO papers report it: for every
/// pose i and the first pose j whose ground-truth path length from i reaches distance_m, the
/// relative translation error ‖t(E)‖ and the relative yaw error |yaw(R_gt,ijᵀ R_est,ij)| of
/// E = (T_gt,i⁻¹ T_gt,j)⁻¹ (T_est,i⁻¹ T_est,j), each divided by the path length i→j.
struct DriftResult {
  double translation_percent = 0.0;  ///< mean ‖t(E)‖ / length × 100 [%]
  double yaw_deg_per_m = 0.0;        ///< mean |yaw(E)| / length [°/m]
  int count = 0;                     ///< pairs (0: the path is shorter than distance_m)
};
DriftResult DriftOverDistance(const std::vector<Eigen::Isometry3d>& T_world_est,
                              const std::vector<Eigen::Isometry3d>& T_world_gt, double distance_m);
/// RMSE of the roll/pitch error, the angle between the estimated and the true gravity
/// direction in the body frame, without alignment (a gravity-aligned odometry frame observes
/// it) [rad].
double TiltRmse(const std::vector<Eigen::Isometry3d>& T_world_est, const std::vector<Eigen::Isometry3d>& T_world_gt);

/// Normalised estimation error squared of poses against the covariance they were reported with:
/// for each pose whose Σ is positive definite, ξ = T_gt ⊖ T_est (so T_gt = T_est·Exp(ξ), the
/// right perturbation of OdometryEstimate::cov, se3.h) and ξᵀ Σ⁻¹ ξ. The mean is the dimension,
/// 6, for a consistent estimator; above it the covariance is too small, below it too large.
/// The parts say where an inconsistency is: the rotation and the translation block alone (3 each
/// when consistent) and the heading, the world-frame yaw of the rotation error R_est·φ against
/// its variance (R_est·Σ_φ·R_estᵀ)_zz (1 when consistent).
struct NeesResult {
  double mean = 0.0;           ///< mean ξᵀ Σ⁻¹ ξ over `count` poses [-]
  double rotation_mean = 0.0;  ///< mean φᵀ Σ_φφ⁻¹ φ [-]
  double position_mean = 0.0;  ///< mean ρᵀ Σ_ρρ⁻¹ ρ [-]
  double yaw_mean = 0.0;       ///< mean of the world-frame yaw error² over its variance [-]
  int count = 0;               ///< poses with a positive-definite Σ (the start, Σ = 0, is left out)
};
NeesResult PoseNees(const std::vector<Eigen::Isometry3d>& T_world_est, const std::vector<Eigen::Isometry3d>& T_world_gt,
                    const std::vector<Matrix6d>& cov);

/// The gravity-aligned frame at a body pose, as SubmapBuilder builds a submap origin: the
/// position of the body, z up (world gravity along −z), x the body x made horizontal (body y
/// when body x is vertical). The ground-truth submap origin is this of the exact body pose.
Eigen::Isometry3d GravityAlignedFrame(const Eigen::Isometry3d& T_world_body);

}  // namespace regolith::slam
