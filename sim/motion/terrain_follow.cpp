#include "sim/motion/terrain_follow.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith::sim::motion {

Eigen::Matrix3d RotationZYX(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d OmegaBodyZYX(const Vector6d& q, const Vector6d& dq) {
  const double sp = std::sin(q[kPitch]), cp = std::cos(q[kPitch]);
  const double sr = std::sin(q[kRoll]), cr = std::cos(q[kRoll]);
  return {dq[kRoll] - sp * dq[kYaw],
          cr * dq[kPitch] + sr * cp * dq[kYaw],
          -sr * dq[kPitch] + cr * cp * dq[kYaw]};
}

std::array<Eigen::Vector3d, 4> WheelContactsBody(const PathConfig& config) {
  const double f = 0.5 * config.wheelbase_m, l = 0.5 * config.track_m, h = -config.body_height_m;
  return {Eigen::Vector3d(f, l, h), Eigen::Vector3d(f, -l, h), Eigen::Vector3d(-f, l, h),
          Eigen::Vector3d(-f, -l, h)};
}

Vector6d RestingPose(const terrain::Heightfield& ground, const PathConfig& config,
                     const Eigen::Vector2d& xy, double yaw, const std::string& where) {
  const Eigen::Vector2d forward(std::cos(yaw), std::sin(yaw)), left(-forward.y(), forward.x());
  const double f = 0.5 * config.wheelbase_m, l = 0.5 * config.track_m;
  double z[4];  // front-left, front-right, rear-left, rear-right
  const double sf[4] = {f, f, -f, -f}, sl[4] = {l, -l, l, -l};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d w = xy + sf[k] * forward + sl[k] * left;
    if (!ground.Contains(w.x(), w.y())) {
      std::ostringstream msg;
      msg << where << ": the rover leaves the terrain at (" << w.x() << ", " << w.y() << ")";
      throw std::invalid_argument(msg.str());
    }
    z[k] = ground.HeightAt(w.x(), w.y());
  }
  // Least-squares plane through the four contacts: z = z_c + g_f·forward + g_l·left.
  const double g_forward = (z[0] + z[1] - z[2] - z[3]) / (2.0 * config.wheelbase_m);
  const double g_left = (z[0] - z[1] + z[2] - z[3]) / (2.0 * config.track_m);
  const double z_center = 0.25 * (z[0] + z[1] + z[2] + z[3]);
  // Body x and y in that plane: tan(pitch) = −g_f, tan(roll) = g_l·cos(pitch) (exact for planes).
  const double pitch = -std::atan(g_forward);
  const double roll = std::atan(g_left * std::cos(pitch));
  const Eigen::Vector3d normal = RotationZYX(yaw, pitch, roll).col(2);
  Vector6d pose;
  pose.head<3>() = Eigen::Vector3d(xy.x(), xy.y(), z_center) + config.body_height_m * normal;
  pose[kYaw] = yaw;
  pose[kPitch] = pitch;
  pose[kRoll] = roll;
  return pose;
}

}  // namespace regolith::sim::motion
