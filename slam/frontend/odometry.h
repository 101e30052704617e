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
  UncertainPose Pose() const { return {T_odom_body, cov}; }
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
};

}  // namespace regolith::slam
