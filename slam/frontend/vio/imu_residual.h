#pragma once
// Preintegrated IMU residual between window states i and j (Forster et al., TRO 2017, eq. 45),
// 9 residuals whitened by the preintegration covariance:
//     r_R = Log( ΔR(b_g,i)ᵀ · R_iᵀ R_j )
//     r_v = R_iᵀ(v_j − v_i − g·Δt) − Δv(b_i)
//     r_p = R_iᵀ(p_j − p_i − v_i·Δt − ½g·Δt²) − Δp(b_i)
//     r   = L·[r_R; r_v; r_p],   LᵀL = Σ⁻¹ (Σ of [δφ, δv, δp], ImuPreintegration::covariance)
// where the deltas are corrected to first order for the bias of state i:
//     ΔR(b) = ΔR·Exp(J_R·δb_g),  Δv(b) = Δv + J_v_bg·δb_g + J_v_ba·δb_a,  Δp(b) likewise.
// g is world (odometry frame) gravity, (0, 0, −|g|). Parameter blocks: pose_i [7], speed-bias_i
// [9], pose_j [7], speed-bias_j [9] (pose_manifold.h); speed-bias_j enters through v_j only.
// Differentiated automatically (Ceres Jets), so there is no hand-written Jacobian to check.
#include <ceres/autodiff_cost_function.h>

#include <Eigen/Cholesky>
#include <memory>

#include "slam/frontend/vio/imu_preintegration.h"
#include "slam/frontend/vio/pose_manifold.h"

namespace regolith::slam::vio {

/// LᵀL = Σ⁻¹, with Σ floored on its diagonal so that a near-empty interval stays invertible.
template <int N>
Eigen::Matrix<double, N, N> SqrtInformation(Eigen::Matrix<double, N, N> cov, double floor) {
  cov = 0.5 * (cov + cov.transpose());
  cov.diagonal().array() += floor;
  const Eigen::Matrix<double, N, N> info = cov.inverse();
  return Eigen::LLT<Eigen::Matrix<double, N, N>>(0.5 * (info + info.transpose())).matrixU();
}

class ImuResidual {
 public:
  ImuResidual(std::shared_ptr<const ImuPreintegration> preintegration, double gravity_mps2)
      : pre_(std::move(preintegration)),
        g_(0.0, 0.0, -gravity_mps2),
        sqrt_info_(SqrtInformation<9>(pre_->covariance(), 1e-12)) {}

  static ceres::CostFunction* Create(std::shared_ptr<const ImuPreintegration> preintegration, double gravity_mps2) {
    return new ceres::AutoDiffCostFunction<ImuResidual, 9, kPoseSize, kSpeedBiasSize, kPoseSize, kSpeedBiasSize>(
        new ImuResidual(std::move(preintegration), gravity_mps2));
  }

  template <class T>
  bool operator()(const T* pose_i, const T* sb_i, const T* pose_j, const T* sb_j, T* residual) const {
    using M3 = Eigen::Matrix<T, 3, 3>;
    const Vec3<T> p_i = PosePosition(pose_i), p_j = PosePosition(pose_j);
    const Eigen::Quaternion<T> q_i = PoseRotation(pose_i), q_j = PoseRotation(pose_j);
    const Vec3<T> v_i(sb_i[0], sb_i[1], sb_i[2]), v_j(sb_j[0], sb_j[1], sb_j[2]);
    const Vec3<T> dbg = Vec3<T>(sb_i[3], sb_i[4], sb_i[5]) - pre_->gyro_bias().cast<T>();
    const Vec3<T> dba = Vec3<T>(sb_i[6], sb_i[7], sb_i[8]) - pre_->accel_bias().cast<T>();
    const Eigen::Quaternion<T> dq =
        Eigen::Quaternion<T>(pre_->dR().cast<T>()) * QuatExp<T>(pre_->J_R_bg().cast<T>() * dbg);
    const Vec3<T> dv = pre_->dv().cast<T>() + pre_->J_v_bg().cast<T>() * dbg + pre_->J_v_ba().cast<T>() * dba;
    const Vec3<T> dp = pre_->dp().cast<T>() + pre_->J_p_bg().cast<T>() * dbg + pre_->J_p_ba().cast<T>() * dba;
    const T dt(pre_->dt_s());
    const Vec3<T> g = g_.cast<T>();
    const M3 Rt_i = q_i.conjugate().toRotationMatrix();
    Eigen::Matrix<T, 9, 1> r;
    r.template segment<3>(0) = QuatLog(Eigen::Quaternion<T>(dq.conjugate() * q_i.conjugate() * q_j));
    r.template segment<3>(3) = Rt_i * (v_j - v_i - g * dt) - dv;
    r.template segment<3>(6) = Rt_i * (p_j - p_i - v_i * dt - T(0.5) * g * dt * dt) - dp;
    Eigen::Map<Eigen::Matrix<T, 9, 1>> out(residual);
    out = sqrt_info_.cast<T>() * r;
    return true;
  }

 private:
  std::shared_ptr<const ImuPreintegration> pre_;
  Eigen::Vector3d g_;
  Eigen::Matrix<double, 9, 9> sqrt_info_;
};

}  // namespace regolith::slam::vio
