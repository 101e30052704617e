#pragma once
// A dataset's declared body frame B vs. the SLAM's body, which is the IMU (DESIGN.md §3). Real
// EuRoC has B = IMU (imu0's T_BS is the identity); a rig that declares another B gives the IMU's
// pose T_B_imu in imu0/sensor.yaml, and its ground truth is of B. The reader moves it to the IMU.
#include <Eigen/Geometry>
#include <vector>

#include "slam/io/euroc_reader.h"

namespace regolith::slam::io {

/// True if T is exactly the identity (then nothing is moved).
bool IsIdentity(const Eigen::Isometry3d& T);

/// Ground truth of B moved to the IMU at T_B_imu: T_world_imu = T_world_B·T_B_imu and, if the
/// file carries velocities, v_imu = v_B + R_world_B·(ω_B × p_B_imu), with ω_B from central
/// differences of the orientations (second-order one-sided at the ends). Biases are the IMU's
/// already.
std::vector<GroundTruthPose> GroundTruthOfImu(std::vector<GroundTruthPose> body_truth,
                                              const Eigen::Isometry3d& T_body_imu);

}  // namespace regolith::slam::io
