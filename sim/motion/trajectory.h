#pragma once
// Rover path: primitives -> a C2 spline in time at cruise speed with smooth accel/brake,
// the body pose following the terrain. DESIGN.md §4 sim/. Body frame: x forward, y left, z up.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/motion/vibration.h"
#include "terrain/heightfield.h"

namespace regolith::sim {

/// One path primitive. Angles in rad, lengths in m; `kind` selects which fields are read.
/// Semantics (each segment starts where the previous one ended, at the current heading):
///  line: straight to `to`. waypoints: straight lines through `waypoints`; line-line corners are
///  blended with arcs. arc: tangent arc of radius_m sweeping angle_rad (+ left); `center` unused.
///  circle: one full loop about `center`; a tangent approach line is driven first if the rover is
///  not on the circle (error if inside). figure-eight: drives to `center` (the crossing point),
///  then a left and a right lobe of radius_m (right first if clockwise), tangent to the heading.
///  turn-in-place: yaw by angle_rad at rest. stop: zero velocity for duration_s. revisit: the
///  pieces of segment `revisit_segment` again (after a transit line to their start), offset
///  laterally, optionally reversed, turned by cross_angle_rad about the midpoint of its length
///  (so it crosses the original there at that angle; π retraces a straight original in reverse),
///  with the body yawed by heading_offset_rad vs. the path.
///  Corners that cannot be blended (after arcs, at revisit starts, heading offset changes)
///  become a stop with a turn in place.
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
  double cross_angle_rad = 0.0;                      ///< revisit: the path turned by this about its
                                                     ///< midpoint (crosses the original there) [rad]
  std::vector<Eigen::Vector2d> waypoints;            ///< waypoints: points to pass through [m]
};

struct PathConfig {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< start position [m]
  double start_heading_rad = 0.0;  ///< initial yaw, counter-clockwise from x (east) [rad]
  double speed_mps = 0.2;          ///< cruise speed [m/s]
  double max_accel_mps2 = 0.1;     ///< accelerate / brake limit [m/s²]
  double max_yaw_rate_rps = 0.3;   ///< turn-in-place and corner limit [rad/s]
  double max_yaw_accel_rps2 = 0.2;  ///< turn-in-place angular acceleration limit [rad/s²]
  double corner_radius_m = 0.0;    ///< corner blend radius; 0 = speed / max_yaw_rate [m]
  double wheelbase_m = 0.6;        ///< footprint for roll/pitch from the ground plane [m]
  double track_m = 0.6;            ///< lateral wheel spacing of the footprint [m]
  double body_height_m = 0.3;      ///< body origin above the ground plane, along its normal [m]
  double smoothing_m = 0.05;       ///< spline knot spacing; terrain detail below it is smoothed [m]
  VibrationConfig vibration;       ///< ride vibration added to the body pose (images, IMU and truth)
  std::vector<PathSegment> segments;
  /// The segments are not listed: a scenario file's `segments:` list has its own reader.
  template <class V>
  void VisitFields(V& v) {
    using terrain::config::Bound;
    v.Vec("start", start, "m", "start position (x east, y north)");
    v.Angle("start_heading_deg", start_heading_rad, Bound::Closed(-360.0, 360.0), "initial yaw, counter-clockwise from x (east)");
    v.Num("speed_mps", speed_mps, "m/s", Bound::Positive(), "cruise speed");
    v.Num("max_accel_mps2", max_accel_mps2, "m/s^2", Bound::Positive(), "accelerate / brake limit");
    v.Angle("max_yaw_rate_dps", max_yaw_rate_rps, Bound::Positive(), "turn-in-place and corner limit [deg/s]");
    v.Angle("max_yaw_accel_dps2", max_yaw_accel_rps2, Bound::Positive(), "turn-in-place angular acceleration limit [deg/s^2]");
    v.Num("corner_radius_m", corner_radius_m, "m", Bound::NonNegative(), "corner blend radius; 0 = speed / max_yaw_rate");
    v.Num("wheelbase_m", wheelbase_m, "m", Bound::Positive(), "footprint length for roll/pitch from the ground plane");
    v.Num("track_m", track_m, "m", Bound::Positive(), "lateral wheel spacing of the footprint");
    v.Num("body_height_m", body_height_m, "m", Bound::NonNegative(), "body origin above the ground plane, along its normal");
    v.Num("smoothing_m", smoothing_m, "m", Bound::Positive(), "spline knot spacing; terrain detail below it is smoothed");
    v.Sub("vibration", vibration);
  }
  bool IsValid(std::string* why) const;  ///< bounds + a non-empty list of valid segments
};

struct BodyState {
  int64_t t_ns = 0;
  Eigen::Isometry3d T_world_body;
  Eigen::Vector3d v_world;        ///< velocity [m/s]
  Eigen::Vector3d a_world;        ///< acceleration (no gravity) [m/s²]
  Eigen::Vector3d omega_body;     ///< angular velocity in the body frame [rad/s]
  Eigen::Vector3d alpha_body;     ///< angular acceleration in the body frame [rad/s²]
  int segment = 0;                ///< index of the path segment being executed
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
  /// Wheel travel up to t: path length plus the wheels' arc in turns in place [m] (drives the
  /// ride vibration).
  double WheelTravelAt(int64_t t_ns) const;
  const PathConfig& config() const;

  struct Impl;
  ~Trajectory();
  Trajectory(Trajectory&&) noexcept;
  Trajectory& operator=(Trajectory&&) noexcept;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace regolith::sim
