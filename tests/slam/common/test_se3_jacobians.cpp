// Finite-difference checks of the pose Jacobians with non-trivial inputs. ComposeJacobians takes
// T_a_b but the math never needs it: with right perturbations, T_ab·Exp(ξ_ab)·T_bc·Exp(ξ_bc) =
// T_ac·Exp(Ad(T_bc⁻¹)ξ_ab)·Exp(ξ_bc), so J_first = Ad(T_bc⁻¹) and J_second = I whatever T_a_b is.
// These tests show that numerically, for several far-from-identity T_a_b.
#include <gtest/gtest.h>

#include "slam/common/se3.h"

namespace regolith::slam {
namespace {

Eigen::Isometry3d Pose(double rx, double ry, double rz, double x, double y, double z) {
  Vector6d xi;
  xi << rx, ry, rz, x, y, z;
  return ExpSE3(xi);
}

/// ∂/∂ξ_i of Log(f(0)⁻¹·f(ξ)) by central differences.
template <class F>
Matrix6d NumericJacobian(F f) {
  constexpr double h = 1e-6;
  const Eigen::Isometry3d T0 = f(Vector6d::Zero());
  Matrix6d J;
  for (int i = 0; i < 6; ++i) {
    const Vector6d d = Vector6d::Unit(i) * h;
    J.col(i) = (LogSE3(T0.inverse() * f(d)) - LogSE3(T0.inverse() * f(-d))) / (2 * h);
  }
  return J;
}

TEST(Se3Jacobians, ComposeJacobiansMatchFiniteDifferencesForAnyTab) {
  const Eigen::Isometry3d T_b_c = Pose(0.3, -0.2, 1.1, 2.0, -1.0, 0.5);
  for (const Eigen::Isometry3d& T_a_b : {Pose(0, 0, 0, 0, 0, 0), Pose(1.2, 0.4, -2.0, 5.0, 3.0, -2.0),
                                         Pose(-0.7, 1.5, 0.2, -10.0, 0.1, 4.0)}) {
    const PoseJacobians J = ComposeJacobians(T_a_b, T_b_c);
    const Matrix6d J1 = NumericJacobian([&](const Vector6d& xi) { return T_a_b * ExpSE3(xi) * T_b_c; });
    const Matrix6d J2 = NumericJacobian([&](const Vector6d& xi) { return T_a_b * T_b_c * ExpSE3(xi); });
    EXPECT_LT((J.J_first - J1).norm(), 1e-6) << "J_first\n" << J.J_first << "\nnumeric\n" << J1;
    EXPECT_LT((J.J_second - J2).norm(), 1e-6) << "J_second\n" << J.J_second << "\nnumeric\n" << J2;
  }
}

TEST(Se3Jacobians, BetweenJacobiansMatchFiniteDifferences) {
  const Eigen::Isometry3d T_w_a = Pose(1.2, 0.4, -2.0, 5.0, 3.0, -2.0);
  const Eigen::Isometry3d T_w_b = Pose(0.3, -0.2, 1.1, 2.0, -1.0, 0.5);
  const PoseJacobians J = BetweenJacobians(T_w_a, T_w_b);
  const Matrix6d J1 = NumericJacobian([&](const Vector6d& xi) { return (T_w_a * ExpSE3(xi)).inverse() * T_w_b; });
  const Matrix6d J2 = NumericJacobian([&](const Vector6d& xi) { return T_w_a.inverse() * T_w_b * ExpSE3(xi); });
  EXPECT_LT((J.J_first - J1).norm(), 1e-6) << "J_first\n" << J.J_first << "\nnumeric\n" << J1;
  EXPECT_LT((J.J_second - J2).norm(), 1e-6);
}

}  // namespace
}  // namespace regolith::slam
