#pragma once
// The sliding window of the VIO: the latest `window_size` frame states (pose, velocity, gyro and
// accelerometer bias) and the stereo landmarks they observe, optimised jointly in Ceres with
//  - stereo reprojection residuals under a Huber loss (reprojection_residual.h),
//  - preintegrated IMU residuals between consecutive states (imu_residual.h),
//  - bias random-walk residuals (bias_residual.h),
//  - the prior from marginalisation (marginalization_prior.h).
// When the window is full the oldest state is marginalised with the landmarks it observes
// (Schur complement, linear_system.h); a track that goes on is re-triangulated as a new
// landmark in the next frame, so no measurement is counted twice.
// Landmarks live in the odometry frame; the first state's prior fixes the gauge.
// The covariance and the marginalisation linearise every state that is part of a prior at its
// first estimate (first-estimate Jacobians, Huang, Mourikis & Roumeliotis 2010): linearised at
// the current values instead, the prior and the newer factors disagree on the unobservable
// directions, and the window gains information on yaw that no measurement gives. Ceres still
// optimises with Jacobians at the current values. A landmark too weakly observed to eliminate
// is left out with all its factors (linear_system.h): kept, it acted as a known point, and the
// information on the global yaw jumped up to 13× in one frame on quick lab_long.
#include <ceres/loss_function.h>

#include <deque>
#include <map>
#include <memory>
#include <vector>

#include "slam/common/se3.h"
#include "slam/frontend/vio/bias_residual.h"
#include "slam/frontend/vio/feature_tracker.h"
#include "slam/frontend/vio/imu_residual.h"
#include "slam/frontend/vio/marginalization_prior.h"
#include "slam/frontend/vio/reprojection_residual.h"

namespace regolith::slam::vio {

using Vector15d = Eigen::Matrix<double, 15, 1>;

struct WindowState {
  int64_t t_ns = 0;
  double pose[kPoseSize] = {0, 0, 0, 0, 0, 0, 1};  ///< T_odom_body (pose_manifold.h)
  double speed_bias[kSpeedBiasSize] = {};          ///< v_odom [m/s], b_g [rad/s], b_a [m/s²]
  std::shared_ptr<const ImuPreintegration> imu_from_previous;  ///< null for the oldest state
  std::unique_ptr<ceres::CostFunction> imu_cost, bias_cost;    ///< factors to the previous state
  /// First estimate: pose and speed-bias when the state entered its first prior, the point at
  /// which every linearisation of the window evaluates its Jacobians from then on.
  bool has_first_estimate = false;
  double pose_first[kPoseSize] = {0, 0, 0, 0, 0, 0, 1};
  double speed_bias_first[kSpeedBiasSize] = {};
  Eigen::Isometry3d T() const { return GetPose(pose); }
  Eigen::Vector3d velocity() const { return Eigen::Vector3d(speed_bias); }
  Eigen::Vector3d gyro_bias() const { return Eigen::Vector3d(speed_bias + 3); }
  Eigen::Vector3d accel_bias() const { return Eigen::Vector3d(speed_bias + 6); }
};

/// Marginal covariances of the two newest poses (tangent [φ, ρ], right perturbation, se3.h).
struct WindowCovariance {
  bool valid = false;
  Matrix6d newest = Matrix6d::Zero();
  Matrix6d previous = Matrix6d::Zero();
  Matrix6d cross = Matrix6d::Zero();  ///< E[ξ_previous ξ_newestᵀ]
};

class VioWindow {
 public:
  VioWindow(const VioConfig& config, const StereoCamera& camera);
  ~VioWindow();

  void Reset();
  bool empty() const { return states_.empty(); }
  size_t size() const { return states_.size(); }
  const WindowState& newest() const { return *states_.back(); }
  const WindowState& oldest() const { return *states_.front(); }
  size_t landmark_count() const { return landmarks_.size(); }

  /// The first state, with a diagonal prior of 1σ `sigma` over [φ, ρ, v, b_g, b_a].
  void Start(int64_t t_ns, const Eigen::Isometry3d& T_odom_body, const Eigen::Vector3d& velocity,
             const Eigen::Vector3d& gyro_bias, const Eigen::Vector3d& accel_bias, const Vector15d& sigma);
  /// A new state at t_ns, predicted from the newest by `preintegration` (which started there).
  void AddState(int64_t t_ns, std::shared_ptr<const ImuPreintegration> preintegration);
  /// The newest state's observations: tracked landmarks get one, new stereo tracks become landmarks.
  void AddObservations(const std::vector<Track>& tracks);
  /// Ceres over the window, then observations beyond 5σ removed.
  void Optimize();
  /// The marginal covariances of the two newest poses from the linearised window.
  WindowCovariance Covariance() const;
  /// Marginalises the oldest state (and its landmarks) while the window holds more than window_size.
  void MarginalizeIfFull();

 private:
  struct Observation {
    StereoObservation obs;
    std::unique_ptr<ceres::CostFunction> cost;
  };
  struct Landmark {
    double xyz[3] = {0, 0, 0};  ///< P_odom [m]
    std::map<int64_t, Observation> obs;  ///< by state time
  };
  std::vector<FactorRef> Factors(bool only_touching_oldest) const;
  /// Pose and speed-bias blocks of every state; `first_estimates`: with their first estimates
  /// as linearisation points (for the covariance and the marginalisation).
  std::vector<StateBlock> StateBlocks(bool first_estimates = false) const;
  WindowState* StateAt(int64_t t_ns) const;
  bool Triangulate(const WindowState& state, const Track& track, double* xyz) const;
  void RemoveOutliers();
  void MarginalizeOldest();

  VioConfig config_;
  StereoCamera camera_;
  PoseManifold pose_manifold_;
  ceres::HuberLoss huber_;
  std::deque<std::unique_ptr<WindowState>> states_;
  std::map<int64_t, Landmark> landmarks_;  ///< by track id
  std::vector<std::shared_ptr<MarginalizationPrior>> priors_;
};

}  // namespace regolith::slam::vio
