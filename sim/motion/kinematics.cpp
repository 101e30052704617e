#include "sim/motion/kinematics.h"

#include <Eigen/Geometry>
#include <cmath>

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

Eigen::Vector3d AlphaBodyZYX(const Vector6d& q, const Vector6d& dq, const Vector6d& ddq) {
  const double sp = std::sin(q[kPitch]), cp = std::cos(q[kPitch]);
  const double sr = std::sin(q[kRoll]), cr = std::cos(q[kRoll]);
  const double r1 = dq[kRoll], p1 = dq[kPitch], y1 = dq[kYaw];
  const double r2 = ddq[kRoll], p2 = ddq[kPitch], y2 = ddq[kYaw];
  return {r2 - sp * y2 - cp * p1 * y1,
          cr * p2 - sr * r1 * p1 + sr * cp * y2 + cr * cp * r1 * y1 - sr * sp * p1 * y1,
          -sr * p2 - cr * r1 * p1 + cr * cp * y2 - sr * cp * r1 * y1 - cr * sp * p1 * y1};
}

BodyState BodyFromChannels(const Vector6d& q, const Vector6d& dq, const Vector6d& ddq,
                           double body_height_m) {
  const Eigen::Matrix3d R = RotationZYX(q[kYaw], q[kPitch], q[kRoll]);
  const Eigen::Vector3d w = OmegaBodyZYX(q, dq), alpha = AlphaBodyZYX(q, dq, ddq);
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  BodyState state;
  state.T_world_body.setIdentity();
  state.T_world_body.linear() = R;
  state.T_world_body.translation() = q.head<3>() + body_height_m * R.col(2);
  // d/dt (R·e_z) = R·(ω × e_z);  d²/dt² (R·e_z) = R·(ω̇ × e_z + ω × (ω × e_z)).
  state.v_world = dq.head<3>() + body_height_m * R * w.cross(ez);
  state.a_world = ddq.head<3>() + body_height_m * R * (alpha.cross(ez) + w.cross(w.cross(ez)));
  state.omega_body = w;
  state.alpha_body = alpha;
  return state;
}

}  // namespace regolith::sim::motion
