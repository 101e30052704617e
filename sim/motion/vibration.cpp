#include "sim/motion/vibration.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/motion/kinematics.h"
#include "terrain/random.h"

namespace regolith::sim {

bool VibrationConfig::IsValid(std::string* why) const {
  const auto fail = [&](const char* name, double value, const char* rule) {
    if (why) {
      std::ostringstream out;
      out << "path.vibration: " << name << " = " << value << " " << rule;
      *why = out.str();
    }
    return false;
  };
  const std::pair<const char*, double> rms[] = {{"roll_pitch_rms_rad", roll_pitch_rms_rad},
                                                {"yaw_rms_rad", yaw_rms_rad},
                                                {"vertical_rms_m", vertical_rms_m},
                                                {"roughness_scale", roughness_scale}};
  for (const auto& [name, value] : rms)
    if (!(value >= 0.0 && std::isfinite(value))) return fail(name, value, "must be >= 0");
  if (!(roll_pitch_rms_rad < 0.1)) return fail("roll_pitch_rms_rad", roll_pitch_rms_rad, "must be < 0.1");
  if (!(band_min_hz > 0.0)) return fail("band_min_hz", band_min_hz, "must be > 0");
  if (!(band_max_hz > band_min_hz && band_max_hz <= 100.0))
    return fail("band_max_hz", band_max_hz, "must be in (band_min_hz, 100]");
  if (!(reference_speed_mps > 0.0 && std::isfinite(reference_speed_mps)))
    return fail("reference_speed_mps", reference_speed_mps, "must be > 0");
  if (components < 1 || components > 1024) return fail("components", components, "must be in [1, 1024]");
  return true;
}

RideVibration::RideVibration(const VibrationConfig& c) {
  std::string why;
  if (!c.IsValid(&why)) throw std::invalid_argument(why);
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
