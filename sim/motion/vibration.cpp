#include "sim/motion/vibration.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/motion/kinematics.h"
#include "terrain/random.h"

namespace regolith::sim {

bool VibrationConfig::IsValid(std::string* why) const {
  if (!terrain::config::Validate(*this, why)) return false;
  if (band_max_hz > band_min_hz) return true;
  if (why) {
    std::ostringstream out;
    out << "band_max_hz: " << band_max_hz << " must be > band_min_hz (" << band_min_hz << ")";
    *why = out.str();
  }
  return false;
}

RideVibration::RideVibration(const VibrationConfig& c) {
  std::string why;
  if (!c.IsValid(&why)) throw std::invalid_argument("path.vibration." + why);
  enabled_ = c.enabled && c.roughness_scale > 0.0;
  if (!enabled_) return;
  terrain::Rng rng(c.seed, "ride_vibration");
  const double df = (c.band_max_hz - c.band_min_hz) / c.components;
  double variance = 0.0;  // of the unit-weight sum Σ (f_min/f_i)·sin(...)
  for (int i = 0; i < c.components; ++i) {
    // Frequencies evenly spaced with a seeded jitter inside their slot (no exact periodicity).
    const double f = c.band_min_hz + (i + rng.Uniform(0.25, 0.75)) * df;
    wavenumber_.push_back(2.0 * M_PI * f / c.reference_speed_mps);
    weight_.push_back(c.band_min_hz / f);  // amplitude ∝ 1/f (ISO 8608 displacement PSD ∝ n^-2)
    variance += 0.5 * weight_.back() * weight_.back();  // a sinusoid of amplitude a has variance a²/2
    phase_.push_back({});
    for (double& p : phase_.back()) p = rng.Uniform(0.0, 2.0 * M_PI);
  }
  const double per = c.roughness_scale / std::sqrt(variance);
  amplitude_ = {per * c.vertical_rms_m, per * c.yaw_rms_rad, per * c.roll_pitch_rms_rad, per * c.roll_pitch_rms_rad};
}

void RideVibration::At(double w, motion::Vector6d* q, motion::Vector6d* d1, motion::Vector6d* d2) const {
  q->setZero();
  d1->setZero();
  d2->setZero();
  if (!enabled_) return;
  constexpr int kChannel[4] = {motion::kZ, motion::kYaw, motion::kPitch, motion::kRoll};
  for (size_t i = 0; i < wavenumber_.size(); ++i) {
    const double k = wavenumber_[i];
    for (int c = 0; c < 4; ++c) {
      const double a = amplitude_[c] * weight_[i];
      const double arg = k * w + phase_[i][c], s = std::sin(arg), co = std::cos(arg);
      (*q)[kChannel[c]] += a * s;
      (*d1)[kChannel[c]] += a * k * co;
      (*d2)[kChannel[c]] -= a * k * k * s;
    }
  }
}

}  // namespace regolith::sim
