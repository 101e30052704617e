#pragma once
// Rover path: primitives -> a C2 spline in time at cruise speed with smooth accel/brake,
// the body pose following the terrain. DESIGN.md §4 sim/. Body frame: x forward, y left, z up.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "terrain/heightfield.h"

namespace regolith::sim {

/// One path primitive. Angles in rad, lengths in m; `kind` selects which fields are read.
struct PathSegment {
  enum class Kind { kLine, kArc, kCircle, kFigureEight, kTurnInPlace, kStop, kRevisit, kWaypoints };
  Kind kind = Kind::kLine;
  Eigen::Vector2d to = Eigen::Vector2d::Zero();      ///< line: end point [m]
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< circle / arc / figure-eight centre [m]
  double radius_m = 1.0;                             ///< circle / arc / figure-eight lobe radius [m]
  double angle_rad = 0.0;                            ///< arc sweep, turn-in-place angle (+ = ccw) [rad]
  bool clockwise = false;                            ///< circle direction
  double duration_s = 0.0;                           ///< stop: standing time [s]
  int revisit_segment = 0;                           ///< revisit: index of the earlier segment
  double lateral_offset_m = 0.0;                     ///< revisit: offset to the left of the original [m]
  double heading_offset_rad = 0.0;                   ///< revisit: yaw offset of the body vs. the path [rad]
  bool reverse = false;                              ///< revisit: traverse in the opposite direction
  std::vector<Eigen::Vector2d> waypoints;            ///< waypoints: points to pass through [m]
};

struct PathConfig {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< start position [m]
  double start_heading_rad = 0.0;  ///< initial yaw, counter-clockwise from x (east) [rad]
  double speed_mps = 0.2;          ///< cruise speed [m/s]
  double max_accel_mps2 = 0.1;     ///< accelerate / brake limit [m/s²]
  double max_yaw_rate_rps = 0.3;   ///< turn-in-place and corner limit [rad/s]
  double wheelbase_m = 0.6;        ///< footprint for roll/pitch from the ground plane [m]
  double body_height_m = 0.3;      ///< body origin above the ground [m]
  std::vector<PathSegment> segments;
  bool IsValid(std::string* why) const;
};

struct BodyState {
  int64_t t_ns = 0;
  Eigen::Isometry3d T_world_body;
  Eigen::Vector3d v_world;        ///< velocity [m/s]
  Eigen::Vector3d a_world;        ///< acceleration (no gravity) [m/s²]
  Eigen::Vector3d omega_body;     ///< angular velocity in the body frame [rad/s]
};

class Trajectory {
 public:
  /// Builds the timed spline; throws std::invalid_argument naming the segment for bad input.
  Trajectory(const PathConfig& config, const terrain::Heightfield& ground);
  double duration_s() const;
  int64_t duration_ns() const;
  /// Exact state at time t (clamped to [0, duration]); C2 in time.
  BodyState At(int64_t t_ns) const;
  /// Path length driven up to t [m].
  double DistanceAt(int64_t t_ns) const;
  const PathConfig& config() const;

  struct Impl;
  ~Trajectory();
  Trajectory(Trajectory&&) noexcept;
  Trajectory& operator=(Trajectory&&) noexcept;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace regolith::sim
