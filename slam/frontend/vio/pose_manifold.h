#pragma once
// Parameter blocks of the VIO window and the manifold of a pose block.
//
// Pose block, 7 doubles: [p_x, p_y, p_z, q_x, q_y, q_z, q_w] = T_odom_body, the quaternion in
// Eigen's coefficient order. Its tangent is [φ, ρ] with a RIGHT perturbation, the se3.h
// convention to first order:
//     x ⊞ [φ; ρ] = (p + R·ρ, q ⊗ Exp(φ)),      y ⊟ x = [Log(q_xᵀ ⊗ q_y), R_xᵀ(p_y − p_x)],
// so a 6×6 marginal covariance of a pose block is the Σ of T·Exp(ξ) that odometry reports.
// Speed-bias block, 9 doubles: [v_odom (m/s), b_g (rad/s), b_a (m/s²)], Euclidean.
#include <ceres/autodiff_manifold.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>

namespace regolith::slam::vio {

constexpr int kPoseSize = 7;
constexpr int kPoseTangent = 6;
constexpr int kSpeedBiasSize = 9;

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

/// Exp of a rotation vector as a unit quaternion; exact at φ = 0 for Jets as well.
template <class T>
Eigen::Quaternion<T> QuatExp(const Vec3<T>& phi) {
  T wxyz[4];
  ceres::AngleAxisToQuaternion(phi.data(), wxyz);
  return Eigen::Quaternion<T>(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

/// Log of a unit quaternion as a rotation vector with angle in [0, π].
template <class T>
Vec3<T> QuatLog(const Eigen::Quaternion<T>& q) {
  const T s = q.w() < T(0) ? T(-1) : T(1);
  const T wxyz[4] = {s * q.w(), s * q.x(), s * q.y(), s * q.z()};
  Vec3<T> phi;
  ceres::QuaternionToAngleAxis(wxyz, phi.data());
  return phi;
}

template <class T>
Eigen::Map<const Vec3<T>> PosePosition(const T* pose) {
  return Eigen::Map<const Vec3<T>>(pose);
}
template <class T>
Eigen::Map<const Eigen::Quaternion<T>> PoseRotation(const T* pose) {
  return Eigen::Map<const Eigen::Quaternion<T>>(pose + 3);
}

/// The ⊞ / ⊟ above, for ceres::AutoDiffManifold.
struct PosePlusMinus {
  template <class T>
  bool Plus(const T* x, const T* delta, T* x_plus_delta) const {
    const auto p = PosePosition(x);
    const auto q = PoseRotation(x);
    const Vec3<T> phi(delta[0], delta[1], delta[2]), rho(delta[3], delta[4], delta[5]);
    Eigen::Map<Vec3<T>> p_out(x_plus_delta);
    Eigen::Map<Eigen::Quaternion<T>> q_out(x_plus_delta + 3);
    p_out = p + q * rho;
    q_out = (q * QuatExp(phi)).normalized();
    return true;
  }
  template <class T>
  bool Minus(const T* y, const T* x, T* y_minus_x) const {
    const auto qx = PoseRotation(x);
    const auto qy = PoseRotation(y);
    const Vec3<T> phi = QuatLog(Eigen::Quaternion<T>(qx.conjugate() * qy));
    const Vec3<T> rho = qx.conjugate() * (PosePosition(y) - PosePosition(x));
    for (int i = 0; i < 3; ++i) {
      y_minus_x[i] = phi[i];
      y_minus_x[3 + i] = rho[i];
    }
    return true;
  }
};

using PoseManifold = ceres::AutoDiffManifold<PosePlusMinus, kPoseSize, kPoseTangent>;

/// Writes T into a pose block.
inline void SetPose(const Eigen::Isometry3d& T, double* pose) {
  Eigen::Map<Eigen::Vector3d> p(pose);
  Eigen::Map<Eigen::Quaterniond> q(pose + 3);
  p = T.translation();
  q = Eigen::Quaterniond(T.linear()).normalized();
}
/// Reads a pose block.
inline Eigen::Isometry3d GetPose(const double* pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = PoseRotation(pose).normalized().toRotationMatrix();
  T.translation() = PosePosition(pose);
  return T;
}

}  // namespace regolith::slam::vio
