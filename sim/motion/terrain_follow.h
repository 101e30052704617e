#pragma once
// The rover body resting on the ground: the plane through its four wheel contacts gives roll and
// pitch, the body origin sits body_height_m above that plane along its normal.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "sim/motion/bspline.h"
#include "sim/motion/trajectory.h"
#include "terrain/heightfield.h"

namespace regolith::sim::motion {

/// Pose channels as one vector: body position (x, y, z) [m], then ZYX Euler yaw, pitch, roll [rad].
enum PoseChannel { kX = 0, kY, kZ, kYaw, kPitch, kRoll };

/// R_world_body = Rz(yaw)·Ry(pitch)·Rx(roll).
Eigen::Matrix3d RotationZYX(double yaw, double pitch, double roll);

/// Body angular velocity from ZYX Euler angles and their rates.
Eigen::Vector3d OmegaBodyZYX(const Vector6d& pose, const Vector6d& pose_rate);

/// Wheel contact points in the body frame (front-left, front-right, rear-left, rear-right) [m].
std::array<Eigen::Vector3d, 4> WheelContactsBody(const PathConfig& config);

/// Pose of the body whose footprint centre is at `xy` with heading `yaw`; throws
/// std::invalid_argument("<where>: the rover leaves the terrain ...") off the heightfield.
Vector6d RestingPose(const terrain::Heightfield& ground, const PathConfig& config,
                     const Eigen::Vector2d& xy, double yaw, const std::string& where);

}  // namespace regolith::sim::motion
