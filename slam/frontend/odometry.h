#pragma once
// The odometry interface of the SLAM core (DESIGN.md §4 slam/frontend). Two implementations
// give the same output per stereo frame: `SimulatedOdometry` (ground truth + a seeded drift
// model, for studying loop closing on its own) and the stereo VIO (a separate issue).
#include <Eigen/Geometry>
#include <string>

#include "slam/common/se3.h"
#include "slam/common/types.h"

namespace regolith::slam {

/// One odometry output. The odometry frame is gravity aligned (z up) and coincides with the
/// world frame at the start of the run; it drifts from it afterwards.
struct OdometryEstimate {
  bool valid = false;   ///< false: no estimate for this frame, see `reason`
  std::string reason;   ///< why the estimate is missing (empty when valid)
  int64_t t_ns = 0;     ///< time of the frame [ns]
  Eigen::Isometry3d T_odom_body = Eigen::Isometry3d::Identity();  ///< body (IMU) pose
  /// Σ of ξ in T_odom_body·Exp(ξ) (right perturbation, tangent [rotation, translation],
  /// se3.h) [rad², rad·m, m²]; grows with the distance travelled.
  Matrix6d cov = Matrix6d::Zero();
  Eigen::Vector3d gravity_body = -Eigen::Vector3d::UnitZ();  ///< unit gravity direction, body frame
  /// The first estimate after a tracking loss: the motion from the previous estimate was
  /// dead-reckoned across the loss (MotionSince carries its inflated covariance), so the
  /// submap builder starts a new submap here.
  bool reinitialized = false;
  UncertainPose Pose() const { return {T_odom_body, cov}; }
};

/// The motion between two frames of one odometry run with the covariance of that motion alone
/// (what a pose-graph edge between the two frames needs): T_from_to maps the body at t_to_ns
/// into the body at t_from_ns, and T_gt_from_to = T_from_to·Exp(ζ), ζ ~ N(0, T_from_to.cov)
/// [rad², rad·m, m²]. Not Σ_to − Ad·Σ_from·Adᵀ: the two absolute covariances are correlated,
/// and their difference is neither accurate nor guaranteed positive semi-definite.
struct OdometryMotion {
  bool valid = false;  ///< false: see `reason`
  std::string reason;  ///< why there is no motion (empty when valid)
  int64_t t_from_ns = 0;  ///< the earlier frame [ns]
  int64_t t_to_ns = 0;    ///< the latest frame [ns]
  UncertainPose T_from_to;
};

/// Odometry consuming the sensor stream; ProcessFrame is called once per stereo frame after
/// all IMU samples up to the frame time were passed to ProcessImu. Synchronous, deterministic.
class Odometry {
 public:
  virtual ~Odometry() = default;
  /// "simulated" or "vio": written into reports so a result always says which one ran.
  virtual std::string Name() const = 0;
  virtual void ProcessImu(const ImuSample& sample) = 0;
  virtual OdometryEstimate ProcessFrame(const StereoFrame& frame) = 0;
  /// The motion from the frame at t_from_ns (a time ProcessFrame returned a valid estimate
  /// for) to the latest frame. Invalid, with the reason, for an unknown time.
  virtual OdometryMotion MotionSince(int64_t t_from_ns) const = 0;
};

}  // namespace regolith::slam
