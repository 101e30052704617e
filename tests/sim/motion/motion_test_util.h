#pragma once
// Shared helpers of the motion tests: analytic heightfields, an RK4 strapdown integrator and the
// overlapping Allan deviation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <vector>

#include "sim/motion/imu.h"
#include "sim/motion/trajectory.h"
#include "terrain/heightfield.h"

namespace regolith::sim::motion_test {

/// A heightfield sampling z(x, y) over [x0, x0 + size] × [y0, y0 + size].
inline terrain::Heightfield MakeGround(const std::function<double(double, double)>& z, double x0 = -20.0,
                                       double y0 = -20.0, double size = 40.0, double resolution = 0.05) {
  terrain::Heightfield ground;
  ground.nx = ground.ny = static_cast<int>(std::round(size / resolution)) + 1;
  ground.resolution_m = resolution;
  ground.origin_x_m = x0;
  ground.origin_y_m = y0;
  ground.z.resize(static_cast<size_t>(ground.nx) * ground.ny);
  for (int iy = 0; iy < ground.ny; ++iy)
    for (int ix = 0; ix < ground.nx; ++ix)
      ground.At(ix, iy) = static_cast<float>(z(x0 + ix * resolution, y0 + iy * resolution));
  return ground;
}

/// Gently undulating terrain: a few decimetres over several metres.
inline double Undulating(double x, double y) {
  return 0.15 * std::sin(0.9 * x + 0.3) * std::cos(0.6 * y) + 0.05 * std::sin(0.4 * (x + 2.0 * y));
}

struct NavState {
  Eigen::Quaterniond q_world_body;
  Eigen::Vector3d p_world;
  Eigen::Vector3d v_world;
};

/// Strapdown RK4 over consecutive IMU samples; inputs at the half step are linearly interpolated.
/// Returns the state at every sample time.
inline std::vector<NavState> IntegrateRk4(const NavState& initial, const std::vector<ImuMeasurement>& imu) {
  using Vec10 = Eigen::Matrix<double, 10, 1>;  // q (w, x, y, z), p, v
  const auto derivative = [](const Vec10& y, const Eigen::Vector3d& w, const Eigen::Vector3d& f) {
    const Eigen::Quaterniond q(y[0], y[1], y[2], y[3]);
    const Eigen::Quaterniond dq = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
    Vec10 d;
    d.head<4>() << 0.5 * dq.w(), 0.5 * dq.x(), 0.5 * dq.y(), 0.5 * dq.z();
    d.segment<3>(4) = y.segment<3>(7);
    d.segment<3>(7) = q.normalized() * f + GravityWorld();
    return d;
  };
  Vec10 y;
  y << initial.q_world_body.w(), initial.q_world_body.x(), initial.q_world_body.y(),
      initial.q_world_body.z(), initial.p_world, initial.v_world;
  std::vector<NavState> out;
  const auto push = [&]() {
    out.push_back({Eigen::Quaterniond(y[0], y[1], y[2], y[3]).normalized(), y.segment<3>(4), y.segment<3>(7)});
  };
  push();
  for (size_t k = 0; k + 1 < imu.size(); ++k) {
    const double h = (imu[k + 1].t_ns - imu[k].t_ns) * 1e-9;
    const Eigen::Vector3d w0 = imu[k].gyro, w1 = imu[k + 1].gyro, wm = 0.5 * (w0 + w1);
    const Eigen::Vector3d f0 = imu[k].accel, f1 = imu[k + 1].accel, fm = 0.5 * (f0 + f1);
    const Vec10 k1 = derivative(y, w0, f0);
    const Vec10 k2 = derivative(y + 0.5 * h * k1, wm, fm);
    const Vec10 k3 = derivative(y + 0.5 * h * k2, wm, fm);
    const Vec10 k4 = derivative(y + h * k3, w1, f1);
    y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    y.head<4>().normalize();
    push();
  }
  return out;
}

/// Overlapping Allan deviation of a rate signal sampled every dt, at cluster time m·dt.
inline double AllanDeviation(const std::vector<double>& rate, double dt, int m) {
  std::vector<double> theta(rate.size() + 1, 0.0);  // integrated angle
  for (size_t i = 0; i < rate.size(); ++i) theta[i + 1] = theta[i] + rate[i] * dt;
  const double tau = m * dt;
  double sum = 0.0;
  const size_t n = theta.size();
  for (size_t k = 0; k + 2 * m < n; ++k) {
    const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
    sum += d * d;
  }
  return std::sqrt(sum / (2.0 * tau * tau * (n - 2 * m)));
}

/// The 60 s realistic path: a line, an arc, a full circle, a stop and a line back.
/// The same path without ride vibration: for tests of the smooth path's own geometry.
inline PathConfig Smooth(PathConfig config) {
  config.vibration.enabled = false;
  return config;
}

inline PathConfig RealisticPath() {
  PathConfig config;
  config.start = {-3.0, -2.0};
  config.start_heading_rad = 0.0;
  PathSegment seg;
  seg.kind = PathSegment::Kind::kLine;
  seg.to = {0.0, -2.0};
  config.segments.push_back(seg);
  seg = PathSegment();
  seg.kind = PathSegment::Kind::kArc;
  seg.radius_m = 1.5;
  seg.angle_rad = M_PI / 2;
  config.segments.push_back(seg);
  seg = PathSegment();
  seg.kind = PathSegment::Kind::kCircle;
  seg.center = {0.0, 0.5};
  seg.radius_m = 1.0;
  config.segments.push_back(seg);
  seg = PathSegment();
  seg.kind = PathSegment::Kind::kStop;
  seg.duration_s = 3.0;
  config.segments.push_back(seg);
  seg = PathSegment();
  seg.kind = PathSegment::Kind::kLine;
  seg.to = {-1.0, 0.5};
  config.segments.push_back(seg);
  return config;
}

}  // namespace regolith::sim::motion_test
