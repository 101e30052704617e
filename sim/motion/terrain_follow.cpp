#include "sim/motion/terrain_follow.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith::sim::motion {

std::array<Eigen::Vector3d, 4> WheelContactsBody(const PathConfig& config) {
  const double f = 0.5 * config.wheelbase_m, l = 0.5 * config.track_m, h = -config.body_height_m;
  return {Eigen::Vector3d(f, l, h), Eigen::Vector3d(f, -l, h), Eigen::Vector3d(-f, l, h),
          Eigen::Vector3d(-f, -l, h)};
}

Eigen::Vector3d GroundContact(const terrain::Heightfield& ground, const PathConfig& config,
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
  const Eigen::Vector2d gradient = g_forward * forward + g_left * left;
  return {0.25 * (z[0] + z[1] + z[2] + z[3]), gradient.x(), gradient.y()};
}

void PitchRoll(const Jet& yaw, const Jet& gx, const Jet& gy, Jet* pitch, Jet* roll) {
  const double c = std::cos(yaw.v), s = std::sin(yaw.v), w1 = yaw.d1, w2 = yaw.d2;
  // The gradient in the yawed frame, g_f = gx·c + gy·s and g_l = −gx·s + gy·c, and derivatives.
  Jet gf, gl;
  gf.v = gx.v * c + gy.v * s;
  gl.v = -gx.v * s + gy.v * c;
  gf.d1 = gx.d1 * c + gy.d1 * s + w1 * gl.v;
  gl.d1 = -gx.d1 * s + gy.d1 * c - w1 * gf.v;
  const double rot_f = -gx.d1 * s + gy.d1 * c, rot_l = gx.d1 * c + gy.d1 * s;
  gf.d2 = gx.d2 * c + gy.d2 * s + w1 * rot_f + w2 * gl.v + w1 * gl.d1;
  gl.d2 = -gx.d2 * s + gy.d2 * c - w1 * rot_l - w2 * gf.v - w1 * gf.d1;
  // pitch = −atan(g_f).
  const double kf = 1.0 / (1.0 + gf.v * gf.v);
  pitch->v = -std::atan(gf.v);
  pitch->d1 = -gf.d1 * kf;
  pitch->d2 = -gf.d2 * kf + 2.0 * gf.v * gf.d1 * gf.d1 * kf * kf;
  // roll = atan(u), u = g_l·cos(pitch).
  const double cp = std::cos(pitch->v), sp = std::sin(pitch->v);
  const double u = gl.v * cp, u1 = gl.d1 * cp - gl.v * sp * pitch->d1;
  const double u2 = gl.d2 * cp - 2.0 * gl.d1 * sp * pitch->d1 -
                    gl.v * (cp * pitch->d1 * pitch->d1 + sp * pitch->d2);
  const double ku = 1.0 / (1.0 + u * u);
  roll->v = std::atan(u);
  roll->d1 = u1 * ku;
  roll->d2 = u2 * ku - 2.0 * u * u1 * u1 * ku * ku;
}

Vector6d RestingPose(const terrain::Heightfield& ground, const PathConfig& config,
                     const Eigen::Vector2d& xy, double yaw, const std::string& where) {
  const Eigen::Vector3d contact = GroundContact(ground, config, xy, yaw, where);
  Jet pitch, roll;
  PitchRoll({yaw, 0.0, 0.0}, {contact[1], 0.0, 0.0}, {contact[2], 0.0, 0.0}, &pitch, &roll);
  Vector6d pose;
  pose << xy.x(), xy.y(), contact[0], yaw, pitch.v, roll.v;
  return pose;
}

}  // namespace regolith::sim::motion
