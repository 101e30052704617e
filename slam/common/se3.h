#pragma once
// SE(3) utilities on Eigen::Isometry3d with first-order uncertainty propagation.
//
// Tangent order is [rotation φ, translation ρ] everywhere (DESIGN.md §3), and perturbations
// are on the RIGHT, i.e. in the body frame of the pose they perturb:
//
//     T ⊕ ξ = T · Exp(ξ),      T_a ⊖ T_b = Log(T_b⁻¹ · T_a),      ξ = [φ; ρ] ∈ R⁶.
//
// An UncertainPose {T, Σ} is the Gaussian T · Exp(ξ), ξ ~ N(0, Σ). Exp is the true SE(3)
// exponential, Exp([φ; ρ]) = [Exp(φ), J_l(φ)·ρ] (Barfoot, "State Estimation for Robotics",
// §7.1.3, with the blocks reordered to [φ, ρ]); to first order T·Exp(ξ) = (R·Exp(φ), t + R·ρ).
// The adjoint in this order satisfies T · Exp(ξ) = Exp(Ad(T)·ξ) · T with
//
//     Ad(T) = [ R      0 ]
//             [ [t]×R  R ].
//
// Composition rules (derivations in se3.cpp) assume the inputs are independent unless a
// cross-covariance is passed.
#include "slam/common/types.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace regolith::slam {

using Matrix3d = Eigen::Matrix3d;
using Vector3d = Eigen::Vector3d;

/// A pose with a 6×6 covariance of a right perturbation, tangent order [rotation, translation].
struct UncertainPose {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  ///< the mean
  Matrix6d cov = Matrix6d::Zero();                      ///< Σ of ξ in T·Exp(ξ) [rad², rad·m, m²]
};

/// Skew-symmetric matrix [w]× with [w]×·v = w × v.
Matrix3d Hat(const Vector3d& w);
/// Rodrigues: rotation by |w| [rad] about w/|w|.
Matrix3d ExpSO3(const Vector3d& w);
/// Inverse of ExpSO3, angle in [0, π]. R must be a rotation (checked to 1e-6).
Vector3d LogSO3(const Matrix3d& R);
/// Left Jacobian J_l(w) of SO(3); J_r(w) = J_l(−w).
Matrix3d LeftJacobianSO3(const Vector3d& w);
/// Inverse of the left Jacobian.
Matrix3d LeftJacobianInverseSO3(const Vector3d& w);

/// SE(3) exponential of ξ = [φ; ρ].
Eigen::Isometry3d ExpSE3(const Vector6d& xi);
/// SE(3) logarithm, returns [φ; ρ].
Vector6d LogSE3(const Eigen::Isometry3d& T);
/// Adjoint in tangent order [rotation, translation] (see the header comment).
Matrix6d Adjoint(const Eigen::Isometry3d& T);

/// T ⊕ ξ = T · Exp(ξ).
Eigen::Isometry3d Oplus(const Eigen::Isometry3d& T, const Vector6d& xi);
/// T_a ⊖ T_b = Log(T_b⁻¹ · T_a), so that T_b ⊕ (T_a ⊖ T_b) = T_a.
Vector6d Ominus(const Eigen::Isometry3d& T_a, const Eigen::Isometry3d& T_b);

/// Jacobians of a binary pose operation w.r.t. the right perturbations of its inputs.
struct PoseJacobians {
  Matrix6d J_first = Matrix6d::Identity();   ///< ∂ξ_out/∂ξ_first
  Matrix6d J_second = Matrix6d::Identity();  ///< ∂ξ_out/∂ξ_second
};

/// T_a_c = T_a_b · T_b_c. Jacobians: J_first = Ad(T_b_c⁻¹), J_second = I.
PoseJacobians ComposeJacobians(const Eigen::Isometry3d& T_a_b, const Eigen::Isometry3d& T_b_c);
/// ⊕ of independent uncertain transforms: Σ_ac = Ad(T_bc⁻¹) Σ_ab Ad(T_bc⁻¹)ᵀ + Σ_bc.
UncertainPose Compose(const UncertainPose& a_b, const UncertainPose& b_c);

/// T_a_b = T_w_a⁻¹ · T_w_b. Jacobians: J_first = −Ad(T_a_b⁻¹), J_second = I.
PoseJacobians BetweenJacobians(const Eigen::Isometry3d& T_w_a, const Eigen::Isometry3d& T_w_b);
/// ⊖ (relative pose) of two uncertain poses in a common frame w, with their cross-covariance
/// cross_ab = E[ξ_a ξ_bᵀ] (zero when independent; pass the graph's joint marginal when not).
UncertainPose Between(const UncertainPose& w_a, const UncertainPose& w_b,
                      const Matrix6d& cross_ab = Matrix6d::Zero());

/// T_b_a = T_a_b⁻¹ with Σ_ba = Ad(T_a_b) Σ_ab Ad(T_a_b)ᵀ.
UncertainPose Inverse(const UncertainPose& a_b);

/// Symmetrises and checks a covariance is positive semi-definite (eigenvalues ≥ −tol·max).
bool IsCovariance(const Matrix6d& cov, double tol = 1e-9);
/// Empty when `cov` is a covariance (finite, symmetric, eigenvalues ≥ −tol·max), else why not,
/// e.g. "non-finite entry (3, 3) = nan" or "indefinite: eigenvalue -0.02 (largest 0.5)".
/// Callers report it as an error; a covariance is never clamped to PSD quietly.
std::string CovarianceError(const Matrix6d& cov, double tol = 1e-9);
/// 1σ along the worst direction of a 3×3 covariance block, √λmax; NaN when the block has a
/// non-finite entry, so that `!(sigma <= bound)` fires on it.
double WorstSigma(const Matrix3d& block);

}  // namespace regolith::slam
