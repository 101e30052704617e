#pragma once
// The rover resting on the ground: the least-squares plane through its four wheel contacts gives
// the footprint centre's height and the plane's gradient; pitch and roll follow from that
// gradient and the yaw (the body origin is body_height_m above the centre along the plane
// normal, see kinematics.h). The gradient is kept in world axes, so that on a plane it is
// constant however the rover turns, and pitch/roll are exact there.
#include <Eigen/Core>
#include <array>
#include <string>

#include "sim/motion/bspline.h"
#include "sim/motion/kinematics.h"
#include "sim/motion/trajectory.h"
#include "terrain/heightfield.h"

namespace regolith::sim::motion {

/// A scalar function's value and first two derivatives (with respect to any one parameter).
struct Jet {
  double v = 0.0, d1 = 0.0, d2 = 0.0;
};

/// Wheel contact points in the body frame (front-left, front-right, rear-left, rear-right) [m].
std::array<Eigen::Vector3d, 4> WheelContactsBody(const PathConfig& config);

/// (footprint centre height [m], ∂z/∂x, ∂z/∂y of the contact plane) for the footprint centred
/// at `xy` with heading `yaw`; throws std::invalid_argument("<where>: the rover leaves the
/// terrain ...") off the heightfield.
Eigen::Vector3d GroundContact(const terrain::Heightfield& ground, const PathConfig& config,
                              const Eigen::Vector2d& xy, double yaw, const std::string& where);

/// Pitch and roll putting body x and y in the plane of world gradient (gx, gy) at heading yaw:
/// tan(pitch) = −g_forward, tan(roll) = g_left·cos(pitch); derivatives by the chain rule.
void PitchRoll(const Jet& yaw, const Jet& gx, const Jet& gy, Jet* pitch, Jet* roll);

/// Pose channels (PoseChannel order) of the rover at rest at `xy` with heading `yaw`.
Vector6d RestingPose(const terrain::Heightfield& ground, const PathConfig& config,
                     const Eigen::Vector2d& xy, double yaw, const std::string& where);

}  // namespace regolith::sim::motion
