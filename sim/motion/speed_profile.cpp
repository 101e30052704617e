#include "sim/motion/speed_profile.h"

#include <algorithm>
#include <cmath>

namespace regolith::sim::motion {
namespace {

// Smoothstep S(u) = 10u³ − 15u⁴ + 6u⁵: S' peaks at 15/8, ∫₀¹S = 1/2.
constexpr double kPeakSlope = 1.875;
double S(double u) { return u * u * u * (10.0 + u * (-15.0 + 6.0 * u)); }
double dS(double u) { return 30.0 * u * u * (1.0 + u * (-2.0 + u)); }
double IntS(double u) { return u * u * u * u * (2.5 + u * (-3.0 + u)); }

}  // namespace

SpeedProfile::SpeedProfile(double length, double cruise, double max_accel) : length_(length) {
  // Each ramp lasts T = 1.875·v/a and covers v·T/2; two ramps need 1.875·v²/a.
  cruise_ = std::min(cruise, std::sqrt(length * max_accel / kPeakSlope));
  ramp_time_ = kPeakSlope * cruise_ / max_accel;
  duration_ = 2.0 * ramp_time_ + std::max(0.0, length - cruise_ * ramp_time_) / cruise_;
}

ProfileSample SpeedProfile::At(double t) const {
  t = std::clamp(t, 0.0, duration_);
  const double ramp_length = 0.5 * cruise_ * ramp_time_;
  ProfileSample out;
  if (t < ramp_time_) {
    const double u = t / ramp_time_;
    out.value = cruise_ * ramp_time_ * IntS(u);
    out.rate = cruise_ * S(u);
    out.accel = cruise_ * dS(u) / ramp_time_;
  } else if (t > duration_ - ramp_time_) {
    const double u = (duration_ - t) / ramp_time_;
    out.value = length_ - cruise_ * ramp_time_ * IntS(u);
    out.rate = cruise_ * S(u);
    out.accel = -cruise_ * dS(u) / ramp_time_;
  } else {
    out.value = ramp_length + cruise_ * (t - ramp_time_);
    out.rate = cruise_;
  }
  return out;
}

}  // namespace regolith::sim::motion
