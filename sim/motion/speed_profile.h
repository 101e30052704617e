#pragma once
// Rest-to-rest motion along a scalar parameter (arc length or yaw): a quintic smoothstep ramp
// up to the cruise rate, cruise, and the mirrored ramp down. The rate is C2 and the parameter C3
// in time; at both ends rate, acceleration and jerk are zero, so phases join smoothly.
namespace regolith::sim::motion {

struct ProfileSample {
  double value = 0.0;  ///< parameter reached [m or rad]
  double rate = 0.0;   ///< d/dt [m/s or rad/s]
  double accel = 0.0;  ///< d²/dt² [m/s² or rad/s²]
};

class SpeedProfile {
 public:
  /// Covers `length` (> 0) at `cruise` (> 0) with peak acceleration `max_accel` (> 0); the cruise
  /// rate is lowered when the length is too short to reach it.
  SpeedProfile(double length, double cruise, double max_accel);
  double duration() const { return duration_; }
  double cruise() const { return cruise_; }
  ProfileSample At(double t) const;  ///< t clamped to [0, duration]

 private:
  double length_, cruise_, ramp_time_, duration_;
};

}  // namespace regolith::sim::motion
