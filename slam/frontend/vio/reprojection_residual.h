#pragma once
// Stereo reprojection residual of a landmark in a window state (3 residuals, in pixels/σ):
//     P_c = T_body_camᵀ · T_odom_bodyᵀ · P_odom               (left camera frame, z forward)
//     r   = [ f_x·X/Z + c_x − u_l ;  f_y·Y/Z + c_y − v ;  f_x·(X − B)/Z + c_x − u_r ] / σ_px
// for a rectified pair with baseline B (the right camera at +B along the left camera's x).
// A track without a right match (has_right = false) gives a zero third residual. Parameter
// blocks: pose [7] (pose_manifold.h), landmark [3] = P_odom [m]. Used under a Huber loss.
// A point behind the camera (Z ≤ 1 cm) returns false, so Ceres rejects that step.
#include <ceres/autodiff_cost_function.h>

#include <Eigen/Geometry>

#include "slam/frontend/vio/pose_manifold.h"

namespace regolith::slam::vio {

/// Rectified stereo intrinsics and the left camera in the body frame.
struct StereoCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;  ///< [px]
  double baseline_m = 0;                  ///< [m]
  Eigen::Isometry3d T_body_cam = Eigen::Isometry3d::Identity();
};

/// One observation of a landmark in a frame.
struct StereoObservation {
  double u_left = 0, v_left = 0;  ///< [px]
  double u_right = 0;             ///< [px], when has_right
  bool has_right = false;
};

class StereoReprojectionResidual {
 public:
  StereoReprojectionResidual(const StereoCamera& cam, const StereoObservation& obs, double sigma_px)
      : cam_(cam), obs_(obs), inv_sigma_(1.0 / sigma_px) {}
  static ceres::CostFunction* Create(const StereoCamera& cam, const StereoObservation& obs, double sigma_px) {
    return new ceres::AutoDiffCostFunction<StereoReprojectionResidual, 3, kPoseSize, 3>(
        new StereoReprojectionResidual(cam, obs, sigma_px));
  }
  template <class T>
  bool operator()(const T* pose, const T* point, T* residual) const {
    const Vec3<T> P_odom(point[0], point[1], point[2]);
    const Vec3<T> P_body = PoseRotation(pose).conjugate() * (P_odom - PosePosition(pose));
    const Eigen::Matrix<T, 3, 3> R_cam_body = cam_.T_body_cam.linear().transpose().cast<T>();
    const Vec3<T> P = R_cam_body * (P_body - cam_.T_body_cam.translation().cast<T>());
    if (P.z() < T(0.01)) return false;
    const T inv_z = T(1) / P.z();
    residual[0] = (T(cam_.fx) * P.x() * inv_z + T(cam_.cx) - T(obs_.u_left)) * T(inv_sigma_);
    residual[1] = (T(cam_.fy) * P.y() * inv_z + T(cam_.cy) - T(obs_.v_left)) * T(inv_sigma_);
    residual[2] = obs_.has_right
                      ? (T(cam_.fx) * (P.x() - T(cam_.baseline_m)) * inv_z + T(cam_.cx) - T(obs_.u_right)) * T(inv_sigma_)
                      : T(0);
    return true;
  }

 private:
  StereoCamera cam_;
  StereoObservation obs_;
  double inv_sigma_;
};

}  // namespace regolith::slam::vio
