#pragma once
// Rover body kinematics from its pose channels: the footprint centre c on the ground plane and
// ZYX Euler angles (yaw, pitch, roll), with their first and second time derivatives. The body
// (IMU) origin sits body_height above c along the body z axis: p = c + h·R·e_z.
#include <Eigen/Core>

#include "sim/motion/bspline.h"
#include "sim/motion/trajectory.h"

namespace regolith::sim::motion {

/// Channel order: footprint centre x, y, z [m], then yaw, pitch, roll [rad].
enum PoseChannel { kX = 0, kY, kZ, kYaw, kPitch, kRoll };

/// R_world_body = Rz(yaw)·Ry(pitch)·Rx(roll).
Eigen::Matrix3d RotationZYX(double yaw, double pitch, double roll);

/// Body angular velocity ω = E(roll, pitch)·(roll̇, pitcḣ, yaẇ).
Eigen::Vector3d OmegaBodyZYX(const Vector6d& q, const Vector6d& dq);

/// Body angular acceleration ω̇ = E·η̈ + Ė·η̇.
Eigen::Vector3d AlphaBodyZYX(const Vector6d& q, const Vector6d& dq, const Vector6d& ddq);

/// Pose, velocity, acceleration and angular rates of the body origin (t_ns, segment left 0).
BodyState BodyFromChannels(const Vector6d& q, const Vector6d& dq, const Vector6d& ddq,
                           double body_height_m);

}  // namespace regolith::sim::motion
