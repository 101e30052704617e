#pragma once
// Residual of one relative-pose constraint between two pose-graph nodes a and b.
//
// Each node is one parameter block of 7 doubles [q_w (4, Eigen memory order x, y, z, w);
// p_w (3)] on ceres::ProductManifold<EigenQuaternionManifold, EuclideanManifold<3>>, so that
// T_world_node = (R(q_w), p_w). One block per node (rather than separate q and p blocks) halves
// the block count of the sparse normal equations. The constraint measures T_a_b with covariance Σ of
// a right perturbation in tangent order [rotation, translation] (slam/common/se3.h):
//
//     T_a_b^meas = T_a_b^true · Exp(n),   n ~ N(0, Σ).
//
// The estimate of the relative pose is
//
//     q_ab = q_a⁻¹ ⊗ q_b,      p_ab = R(q_a)ᵀ (p_b − p_a),
//
// and the error is the pose T_meas⁻¹ · T_est expressed as a 6-vector,
//
//     δq = q_ab^meas⁻¹ ⊗ q_ab,        δp = R(q_ab^meas)ᵀ (p_ab − p_ab^meas),
//     e  = [2·vec(δq); δp] ≈ Log(T_meas⁻¹ · T_est)          (first order),
//
// which is the same right-perturbation tangent as Σ. (The ceres pose_graph_3d example keeps δp
// in frame a and orders [translation, rotation]; here δp is rotated into the measured frame b
// so that e and Σ live in exactly the same tangent.) 2·vec(δq) is the rotation vector to first
// order for a small δq with positive scalar part, which holds near the optimum. The whitened
// residual is r = S·e with S = chol(Σ⁻¹) upper triangular, SᵀS = Σ⁻¹, so ‖r‖² is the
// squared Mahalanobis distance of the constraint error.
#include "slam/common/types.h"

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace regolith::slam {

class RelativePoseError {
 public:
  RelativePoseError(const Eigen::Isometry3d& T_a_b_meas, const Matrix6d& sqrt_information)
      : q_ab_meas_(T_a_b_meas.linear()),
        p_ab_meas_(T_a_b_meas.translation()),
        sqrt_information_(sqrt_information) {
    q_ab_meas_.normalize();
  }

  /// pose_a, pose_b: [qx, qy, qz, qw, px, py, pz] of T_world_a, T_world_b.
  template <typename T>
  bool operator()(const T* const pose_a, const T* const pose_b, T* residuals_ptr) const {
    Eigen::Map<const Eigen::Quaternion<T>> q_a(pose_a);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_a(pose_a + 4);
    Eigen::Map<const Eigen::Quaternion<T>> q_b(pose_b);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_b(pose_b + 4);

    const Eigen::Quaternion<T> q_a_inverse = q_a.conjugate();
    const Eigen::Quaternion<T> q_ab_est = q_a_inverse * q_b;
    const Eigen::Matrix<T, 3, 1> p_ab_est = q_a_inverse * (p_b - p_a);

    const Eigen::Quaternion<T> q_meas_inverse = q_ab_meas_.template cast<T>().conjugate();
    Eigen::Quaternion<T> delta_q = q_meas_inverse * q_ab_est;
    // q and −q are the same rotation. Node quaternions on either side of a ±180° heading lie in
    // opposite hemispheres, which would make 2·vec(δq) the antipode −φ of the small error φ and
    // flip the rotation–translation cross terms of a correlated covariance: take w ≥ 0.
    if (delta_q.w() < T(0)) delta_q.coeffs() = -delta_q.coeffs();

    Eigen::Map<Eigen::Matrix<T, 6, 1>> residuals(residuals_ptr);
    residuals.template head<3>() = T(2.0) * delta_q.vec();
    residuals.template tail<3>() = q_meas_inverse * (p_ab_est - p_ab_meas_.template cast<T>());
    residuals.applyOnTheLeft(sqrt_information_.template cast<T>());
    return true;
  }

  /// sqrt_information = upper-triangular S with SᵀS = Σ⁻¹ (see SqrtInformation()).
  static ceres::CostFunction* Create(const Eigen::Isometry3d& T_a_b_meas,
                                     const Matrix6d& sqrt_information) {
    return new ceres::AutoDiffCostFunction<RelativePoseError, 6, 7, 7>(
        new RelativePoseError(T_a_b_meas, sqrt_information));
  }

  /// S = Lᵀ where Σ⁻¹ = L·Lᵀ (Cholesky of the information matrix).
  static Matrix6d SqrtInformation(const Matrix6d& cov) {
    const Matrix6d information = cov.inverse();
    return information.llt().matrixL().transpose();
  }

  EIGEN_MAKE_ALIGNED_OPERATOR_NEW

 private:
  Eigen::Quaterniond q_ab_meas_;
  Eigen::Vector3d p_ab_meas_;
  Matrix6d sqrt_information_;
};

}  // namespace regolith::slam
