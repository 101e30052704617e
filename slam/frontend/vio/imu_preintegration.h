#pragma once
// IMU preintegration on the manifold between two keyframes (Forster, Carlone, Dellaert,
// Scaramuzza, "On-Manifold Preintegration for Real-Time Visual-Inertial Odometry", TRO 2017).
//
// With bias-corrected rates ω̂ = ω − b̄_g and specific forces â = a − b̄_a, each IMU interval
// [t_k, t_k+1] of length δt (trapezoidal samples ω̂ = ½(ω̂_k + ω̂_k+1), â likewise) updates
//     ΔR_m   = ΔR·Exp(½ω̂δt)                         (the attitude at mid-interval)
//     Δp    += Δv·δt + ½·ΔR_m·â·δt²
//     Δv    += ΔR_m·â·δt
//     ΔR    ← ΔR·Exp(ω̂δt)
// so that, for states i and j (world gravity g, body = IMU frame),
//     R_j = R_i·ΔR,   v_j = v_i + g·Δt + R_i·Δv,   p_j = p_i + v_i·Δt + ½g·Δt² + R_i·Δp.
// The attitude at mid-interval keeps the rotation of the specific force (≈ g) over δt out of
// the error: with ΔR_k instead, a 0.8 rad/s roll in 5 ms steps costs ~1 cm/s in 0.5 s (a turn
// about gravity leaves it unchanged).
//
// Bias Jacobians, the exact derivatives of the scheme above (Forster eq. 44 with ΔR_m):
//     ∂ΔR_m/∂b_g = E_mᵀ·J_R − J_r(½ω̂δt)·½δt,   E_m = Exp(½ω̂δt)      (J_R = ∂ΔR/∂b_g, right)
//     J_p_ba += J_v_ba·δt − ½ΔR_m·δt²,   J_p_bg += J_v_bg·δt − ½ΔR_m[â]×·J_Rm·δt²
//     J_v_ba += −ΔR_m·δt,                J_v_bg += −ΔR_m[â]×·J_Rm·δt
//     J_R    ← Exp(ω̂δt)ᵀ·J_R − J_r(ω̂δt)·δt
// A bias change δb = b − b̄ corrects the deltas to first order:
//     ΔR(b) = ΔR·Exp(J_R·δb_g),  Δv(b) = Δv + J_v_bg·δb_g + J_v_ba·δb_a,  Δp(b) likewise.
//
// Covariance of the preintegration error [δφ, δv, δp] (9×9, right perturbation of ΔR):
//     Σ ← A·Σ·Aᵀ + B_g·(σ_g²/δt)·B_gᵀ + B_a·(σ_a²/δt)·B_aᵀ
//     A = [[Exp(ω̂δt)ᵀ, 0, 0], [−ΔR_m[â]×δt, I, 0], [−½ΔR_m[â]×δt², Iδt, I]]
//     B_g = [J_r(ω̂δt)δt; 0; 0],  B_a = [0; ΔR_mδt; ½ΔR_mδt²]
// with the continuous white-noise densities σ_g [rad/s/√Hz], σ_a [m/s²/√Hz].
#include <Eigen/Core>
#include <vector>

#include "slam/common/types.h"
#include "slam/frontend/vio/vio_config.h"

namespace regolith::slam {

using Matrix9d = Eigen::Matrix<double, 9, 9>;

/// The preintegrated deltas between two times, corrected for a bias.
struct ImuDeltas {
  Eigen::Matrix3d dR = Eigen::Matrix3d::Identity();
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();  ///< [m]
};

class ImuPreintegration {
 public:
  /// Linearisation biases b̄_g [rad/s], b̄_a [m/s²] and the sensor's noise densities.
  ImuPreintegration(const Eigen::Vector3d& gyro_bias, const Eigen::Vector3d& accel_bias, const ImuNoiseConfig& noise);

  /// One interval of length dt_s [s] between two samples (gyro [rad/s], accel [m/s²]).
  void Integrate(double dt_s, const Eigen::Vector3d& gyro0, const Eigen::Vector3d& accel0,
                 const Eigen::Vector3d& gyro1, const Eigen::Vector3d& accel1);
  /// Integrates `samples` over [t0_ns, t1_ns], interpolating linearly at both ends. The samples
  /// must be sorted and cover [t0_ns, t1_ns]; returns false (and integrates nothing) otherwise.
  bool IntegrateSpan(const std::vector<ImuSample>& samples, int64_t t0_ns, int64_t t1_ns);
  /// Re-runs the stored intervals at new linearisation biases (after a large bias change).
  void Repropagate(const Eigen::Vector3d& gyro_bias, const Eigen::Vector3d& accel_bias);

  /// Deltas corrected to first order for the biases (gyro_bias, accel_bias).
  ImuDeltas Corrected(const Eigen::Vector3d& gyro_bias, const Eigen::Vector3d& accel_bias) const;

  double dt_s() const { return dt_s_; }                       ///< Δt [s]
  const Eigen::Matrix3d& dR() const { return dR_; }
  const Eigen::Vector3d& dv() const { return dv_; }
  const Eigen::Vector3d& dp() const { return dp_; }
  const Eigen::Matrix3d& J_R_bg() const { return J_R_bg_; }
  const Eigen::Matrix3d& J_v_bg() const { return J_v_bg_; }
  const Eigen::Matrix3d& J_v_ba() const { return J_v_ba_; }
  const Eigen::Matrix3d& J_p_bg() const { return J_p_bg_; }
  const Eigen::Matrix3d& J_p_ba() const { return J_p_ba_; }
  const Matrix9d& covariance() const { return cov_; }         ///< of [δφ, δv, δp]
  const Eigen::Vector3d& gyro_bias() const { return bg_; }     ///< b̄_g [rad/s]
  const Eigen::Vector3d& accel_bias() const { return ba_; }    ///< b̄_a [m/s²]
  const ImuNoiseConfig& noise() const { return noise_; }

 private:
  struct Interval {
    double dt_s;
    Eigen::Vector3d gyro0, accel0, gyro1, accel1;
  };
  void Reset();
  void Step(const Interval& in);

  Eigen::Vector3d bg_, ba_;
  ImuNoiseConfig noise_;
  std::vector<Interval> intervals_;
  double dt_s_ = 0.0;
  Eigen::Matrix3d dR_;
  Eigen::Vector3d dv_, dp_;
  Eigen::Matrix3d J_R_bg_, J_v_bg_, J_v_ba_, J_p_bg_, J_p_ba_;
  Matrix9d cov_;
};

}  // namespace regolith::slam
