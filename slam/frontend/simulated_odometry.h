#pragma once
// SimulatedOdometry: ground truth plus a seeded drift model, with the matching covariance, so
// that loop closing can be studied without the VIO. Named as simulated everywhere.
//
// Drift model, per frame k, in the distance travelled Δs_k = |Δp_gt,k| (like wheel/visual
// odometry: standing still adds no drift). Error ξ_k of T_gt,k = T_est,k·Exp(ξ_k):
//  1. body-frame random-walk increment: T_est ← T_est,k−1 · ΔT_gt,k · Exp(w_k),
//     w_k ~ N(0, Q·Δs_k),  Q = diag(σ_rp², σ_rp², σ_yaw², σ_xy², σ_xy², σ_z²);
//  2. roll and pitch stay bounded, as in a VIO that observes gravity: the world-frame tilt of
//     the attitude error, δθ = Log(R_gt·R_estᵀ) = R_est·φ (x and y components), is scaled by
//     a_k = σ_s / √(σ_s² + σ_rp²·Δs_k), an Ornstein–Uhlenbeck process whose stationary σ is σ_s
//     (roll_pitch_stationary_sigma_rad); yaw (δθ_z) and position remain random walks, and the
//     yaw error rotates all later motion, so position error grows faster on long traverses.
// Covariance, propagated with the same model to first order (se3.h):
//     Σ_k = F_k Σ_k−1 F_kᵀ + G_k Q Δs_k G_kᵀ,  F_k = G_k·Ad(ΔT_k⁻¹),
//     G_k = blockdiag(R_kᵀ·M_k·R_k, I),  M_k = diag(a_k, a_k, 1)  (the tilt decay, world frame).
// Motion between frames i < k (MotionSince): ζ ≈ ξ_k − Ad(T_ik⁻¹)·ξ_i with ξ_k = Φ_ik ξ_i + η_ik,
// Φ_ik = F_k···F_i+1 and η_ik the noise after i, independent of ξ_i, so
//     Σ_ik = (Φ_ik − Ad(T_ik⁻¹)) Σ_i (…)ᵀ + Cov(η_ik),
// a sum of PSD terms (the first vanishes for a pure random walk, where Φ_ik = Ad(T_ik⁻¹)).
// Implemented as T_est,k = D_k·T_gt,k, so that a zero drift config returns the ground truth bit
// for bit. Memory: one pose, Δs and Σ per frame (~0.5 kB) for MotionSince.
#include <cmath>
#include <map>
#include <vector>

#include "slam/common/config_fields.h"
#include "slam/frontend/odometry.h"

namespace regolith::slam {

struct SimulatedOdometryConfig {
  uint64_t seed = 1;                     ///< drift stream seed (stream "simulated_odometry")
  double sigma_yaw_rad_sqrt_m = 0.004;   ///< yaw random walk [rad/√m]
  double sigma_roll_pitch_rad_sqrt_m = 0.0005;  ///< roll and pitch random walk [rad/√m]
  double sigma_xy_m_sqrt_m = 0.01;       ///< body x/y position random walk [m/√m]
  double sigma_z_m_sqrt_m = 0.005;       ///< body z position random walk [m/√m]
  /// Stationary 1σ of the roll and pitch error (Ornstein–Uhlenbeck) [rad] (0.3°).
  double roll_pitch_stationary_sigma_rad = 0.3 * M_PI / 180.0;
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Num("seed", seed, "-", Bound::Any(), "drift stream seed (stream \"simulated_odometry\")");
    v.Num("sigma_yaw_rad_sqrt_m", sigma_yaw_rad_sqrt_m, "rad/√m", Bound::NonNegative(), "yaw random walk");
    v.Num("sigma_roll_pitch_rad_sqrt_m", sigma_roll_pitch_rad_sqrt_m, "rad/√m", Bound::NonNegative(), "roll and pitch random walk");
    v.Num("sigma_xy_m_sqrt_m", sigma_xy_m_sqrt_m, "m/√m", Bound::NonNegative(), "body x/y position random walk");
    v.Num("sigma_z_m_sqrt_m", sigma_z_m_sqrt_m, "m/√m", Bound::NonNegative(), "body z position random walk");
    v.Angle("roll_pitch_stationary_sigma_deg", roll_pitch_stationary_sigma_rad, Bound::Closed(0, 90),
            "stationary 1σ of the bounded (Ornstein–Uhlenbeck) roll and pitch error");
  }
  bool IsValid(std::string* why) const { return config::Validate(*this, why); }
};

class SimulatedOdometry : public Odometry {
 public:
  explicit SimulatedOdometry(const SimulatedOdometryConfig& config);

  std::string Name() const override { return "simulated"; }
  /// IMU samples are not needed: the drift model acts on ground-truth increments.
  void ProcessImu(const ImuSample&) override {}
  /// Looks up the ground truth at frame.t_ns (fed by AddGroundTruth) and calls Update.
  OdometryEstimate ProcessFrame(const StereoFrame& frame) override;
  /// Exact for the drift model above (to first order); O(1) amortised for a fixed t_from_ns
  /// queried after every frame, O(frames since t_from_ns) otherwise.
  OdometryMotion MotionSince(int64_t t_from_ns) const override;

  /// Ground truth fed by the caller (the scenarios adapter or a dataset reader); times may
  /// arrive in any order. ProcessFrame interpolates between the two neighbours of t_ns.
  void AddGroundTruth(int64_t t_ns, const Eigen::Isometry3d& T_world_body);
  /// Advances the drift to a new ground-truth pose. Times must increase.
  OdometryEstimate Update(int64_t t_ns, const Eigen::Isometry3d& T_world_body);

  double distance_m() const { return distance_m_; }  ///< ground-truth path length so far [m]
  const SimulatedOdometryConfig& config() const { return config_; }

 private:
  SimulatedOdometryConfig config_;
  std::map<int64_t, Eigen::Isometry3d> ground_truth_;
  bool started_ = false;
  int64_t frame_index_ = 0;
  int64_t last_t_ns_ = 0;
  double distance_m_ = 0.0;
  Eigen::Isometry3d T_gt_last_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_est_last_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d D_ = Eigen::Isometry3d::Identity();  ///< T_est = D·T_gt
  Matrix6d cov_ = Matrix6d::Zero();
  struct Frame {
    int64_t t_ns = 0;
    Eigen::Isometry3d T_odom_body = Eigen::Isometry3d::Identity();  ///< the estimate
    double ds_m = 0.0;                ///< ground-truth step from the previous frame [m]
    Matrix6d cov = Matrix6d::Zero();  ///< Σ of ξ at this frame
  };
  std::vector<Frame> history_;
  struct Transition {
    Matrix6d F, N;  ///< ξ_k = F·ξ_k−1 + η, Cov(η) = N
  };
  Transition StepTransition(size_t k) const;
  void DecayTilt(const Eigen::Isometry3d& T_world_body, double a);
  double TiltDecay(double ds_m) const;
  struct MotionCache {  ///< Φ and Cov(η) from history_[from] to history_[upto]
    size_t from = 0, upto = 0;
    bool valid = false;
    Matrix6d Phi = Matrix6d::Identity(), N = Matrix6d::Zero();
  };
  mutable MotionCache cache_;
};

}  // namespace regolith::slam
