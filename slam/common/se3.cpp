#include "slam/common/se3.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace regolith::slam {
namespace {

constexpr double kSmallAngle = 1e-5;  // below this [rad], Taylor series to second order

void CheckRotation(const Matrix3d& R) {
  const double err = (R.transpose() * R - Matrix3d::Identity()).norm();
  if (err > 1e-6 || R.determinant() < 0.0) {
    std::ostringstream msg;
    msg << "LogSO3: not a rotation matrix (|RᵀR − I| = " << err << ", det = " << R.determinant()
        << ")";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

Matrix3d Hat(const Vector3d& w) {
  Matrix3d W;
  W << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return W;
}

Matrix3d ExpSO3(const Vector3d& w) {
  const double theta = w.norm();
  const Matrix3d W = Hat(w);
  if (theta < kSmallAngle) return Matrix3d::Identity() + W + 0.5 * W * W;
  return Matrix3d::Identity() + (std::sin(theta) / theta) * W +
         ((1.0 - std::cos(theta)) / (theta * theta)) * W * W;
}

Vector3d LogSO3(const Matrix3d& R) {
  CheckRotation(R);
  // Via the quaternion: angle = 2·atan2(|v|, w) is accurate both near 0 and near π.
  Eigen::Quaterniond q(R);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double vnorm = q.vec().norm();
  if (vnorm < 1e-12) return 2.0 * q.vec();  // angle ≈ 2|v|
  const double angle = 2.0 * std::atan2(vnorm, q.w());
  return (angle / vnorm) * q.vec();
}

Matrix3d LeftJacobianSO3(const Vector3d& w) {
  const double theta = w.norm();
  const Matrix3d W = Hat(w);
  if (theta < kSmallAngle) return Matrix3d::Identity() + 0.5 * W + W * W / 6.0;
  const double t2 = theta * theta;
  return Matrix3d::Identity() + ((1.0 - std::cos(theta)) / t2) * W +
         ((theta - std::sin(theta)) / (t2 * theta)) * W * W;
}

Matrix3d LeftJacobianInverseSO3(const Vector3d& w) {
  const double theta = w.norm();
  const Matrix3d W = Hat(w);
  if (theta < kSmallAngle) return Matrix3d::Identity() - 0.5 * W + W * W / 12.0;
  const double c = 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Matrix3d::Identity() - 0.5 * W + c * W * W;
}

Eigen::Isometry3d ExpSE3(const Vector6d& xi) {
  const Vector3d phi = xi.head<3>();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = ExpSO3(phi);
  T.translation() = LeftJacobianSO3(phi) * xi.tail<3>();
  return T;
}

Vector6d LogSE3(const Eigen::Isometry3d& T) {
  Vector6d xi;
  xi.head<3>() = LogSO3(T.linear());
  xi.tail<3>() = LeftJacobianInverseSO3(xi.head<3>()) * T.translation();
  return xi;
}

Matrix6d Adjoint(const Eigen::Isometry3d& T) {
  const Matrix3d R = T.linear();
  Matrix6d Ad = Matrix6d::Zero();
  Ad.topLeftCorner<3, 3>() = R;
  Ad.bottomLeftCorner<3, 3>() = Hat(T.translation()) * R;
  Ad.bottomRightCorner<3, 3>() = R;
  return Ad;
}

Eigen::Isometry3d Oplus(const Eigen::Isometry3d& T, const Vector6d& xi) { return T * ExpSE3(xi); }

Vector6d Ominus(const Eigen::Isometry3d& T_a, const Eigen::Isometry3d& T_b) {
  return LogSE3(T_b.inverse() * T_a);
}

// T_ab·Exp(ξ_ab)·T_bc·Exp(ξ_bc) = T_ab·T_bc·Exp(Ad(T_bc⁻¹)ξ_ab)·Exp(ξ_bc)
//                               ≈ T_ac·Exp(Ad(T_bc⁻¹)ξ_ab + ξ_bc)   (first order).
// The Jacobians do not depend on T_a_b (test_se3_jacobians.cpp checks this numerically).
PoseJacobians ComposeJacobians(const Eigen::Isometry3d& /*T_a_b*/, const Eigen::Isometry3d& T_b_c) {
  PoseJacobians J;
  J.J_first = Adjoint(T_b_c.inverse());
  J.J_second = Matrix6d::Identity();
  return J;
}

UncertainPose Compose(const UncertainPose& a_b, const UncertainPose& b_c) {
  const PoseJacobians J = ComposeJacobians(a_b.T, b_c.T);
  UncertainPose out;
  out.T = a_b.T * b_c.T;
  out.cov = J.J_first * a_b.cov * J.J_first.transpose() + b_c.cov;
  out.cov = 0.5 * (out.cov + out.cov.transpose());
  return out;
}

// (T_wa·Exp(ξ_a))⁻¹·T_wb·Exp(ξ_b) = Exp(−ξ_a)·T_ab·Exp(ξ_b) = T_ab·Exp(−Ad(T_ab⁻¹)ξ_a)·Exp(ξ_b).
PoseJacobians BetweenJacobians(const Eigen::Isometry3d& T_w_a, const Eigen::Isometry3d& T_w_b) {
  const Eigen::Isometry3d T_a_b = T_w_a.inverse() * T_w_b;
  PoseJacobians J;
  J.J_first = -Adjoint(T_a_b.inverse());
  J.J_second = Matrix6d::Identity();
  return J;
}

UncertainPose Between(const UncertainPose& w_a, const UncertainPose& w_b, const Matrix6d& cross_ab) {
  const PoseJacobians J = BetweenJacobians(w_a.T, w_b.T);
  const Matrix6d JC = J.J_first * cross_ab;
  UncertainPose out;
  out.T = w_a.T.inverse() * w_b.T;
  out.cov = J.J_first * w_a.cov * J.J_first.transpose() + w_b.cov + JC + JC.transpose();
  out.cov = 0.5 * (out.cov + out.cov.transpose());
  return out;
}

// (T·Exp(ξ))⁻¹ = Exp(−ξ)·T⁻¹ = T⁻¹·Exp(−Ad(T)ξ).
UncertainPose Inverse(const UncertainPose& a_b) {
  const Matrix6d Ad = Adjoint(a_b.T);
  UncertainPose out;
  out.T = a_b.T.inverse();
  out.cov = Ad * a_b.cov * Ad.transpose();
  out.cov = 0.5 * (out.cov + out.cov.transpose());
  return out;
}

bool IsCovariance(const Matrix6d& cov, double tol) {
  if (!cov.allFinite()) return false;
  if ((cov - cov.transpose()).norm() > tol * std::max(1.0, cov.norm())) return false;
  const Eigen::SelfAdjointEigenSolver<Matrix6d> es(0.5 * (cov + cov.transpose()));
  const double max_ev = std::max(es.eigenvalues().maxCoeff(), 0.0);
  return es.eigenvalues().minCoeff() >= -tol * std::max(1.0, max_ev);
}

std::string CovarianceError(const Matrix6d& cov, double tol) {
  std::ostringstream why;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      if (!std::isfinite(cov(r, c))) {
        why << "non-finite entry (" << r << ", " << c << ") = " << cov(r, c);
        return why.str();
      }
  const double asym = (cov - cov.transpose()).norm();
  if (asym > tol * std::max(1.0, cov.norm())) {
    why << "not symmetric: |Σ − Σᵀ| = " << asym;
    return why.str();
  }
  const Eigen::SelfAdjointEigenSolver<Matrix6d> es(0.5 * (cov + cov.transpose()));
  const double min_ev = es.eigenvalues().minCoeff(), max_ev = std::max(es.eigenvalues().maxCoeff(), 0.0);
  if (min_ev < -tol * std::max(1.0, max_ev)) {
    why << "indefinite: eigenvalue " << min_ev << " (largest " << max_ev << ")";
    return why.str();
  }
  return "";
}

double WorstSigma(const Matrix3d& block) {
  if (!block.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  const double max_ev = Eigen::SelfAdjointEigenSolver<Matrix3d>(0.5 * (block + block.transpose())).eigenvalues().maxCoeff();
  return std::sqrt(std::max(0.0, max_ev));
}

}  // namespace regolith::slam
