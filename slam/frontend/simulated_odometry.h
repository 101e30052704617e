#pragma once
// SimulatedOdometry: ground truth plus a seeded drift model, with the matching covariance, so
// that loop closing can be studied without the VIO. Named as simulated everywhere.
//
// Drift model (a body-frame random walk in distance travelled s, like wheel/visual odometry):
//     T_est,k = T_est,k−1 · ΔT_gt,k · Exp(w_k),  ΔT_gt,k = T_gt,k−1⁻¹ T_gt,k,
//     w_k ~ N(0, Q·Δs_k),  Q = diag(σ_rp², σ_rp², σ_yaw², σ_xy², σ_xy², σ_z²),  Δs_k = |Δp_gt,k|.
// Yaw and position errors are random walks in s; the yaw error also rotates all later motion,
// so position error grows faster on long traverses, as real odometry does. The covariance of
// ξ in T_gt = T_est·Exp(ξ) is propagated with the same model to first order (se3.h Compose):
//     Σ_k = Ad(ΔT_k⁻¹) Σ_k−1 Ad(ΔT_k⁻¹)ᵀ + Q·Δs_k.
// Implemented as T_est,k = D_k·T_gt,k with D_k = D_k−1·Exp(Ad(T_gt,k)·w_k), so that a zero
// drift config returns the ground truth bit for bit.
#include <map>

#include "slam/frontend/odometry.h"

namespace regolith::slam {

struct SimulatedOdometryConfig {
  uint64_t seed = 1;                     ///< drift stream seed (stream "simulated_odometry")
  double sigma_yaw_rad_sqrt_m = 0.004;   ///< yaw random walk [rad/√m]
  double sigma_roll_pitch_rad_sqrt_m = 0.0005;  ///< roll and pitch random walk [rad/√m]
  double sigma_xy_m_sqrt_m = 0.01;       ///< body x/y position random walk [m/√m]
  double sigma_z_m_sqrt_m = 0.005;       ///< body z position random walk [m/√m]
  bool IsValid(std::string* why) const;
};

class SimulatedOdometry : public Odometry {
 public:
  explicit SimulatedOdometry(const SimulatedOdometryConfig& config);

  std::string Name() const override { return "simulated"; }
  /// IMU samples are not needed: the drift model acts on ground-truth increments.
  void ProcessImu(const ImuSample&) override {}
  /// Looks up the ground truth at frame.t_ns (fed by AddGroundTruth) and calls Update.
  OdometryEstimate ProcessFrame(const StereoFrame& frame) override;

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
};

}  // namespace regolith::slam
