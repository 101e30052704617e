#pragma once
// Ride vibration of the rover body (issue 14): band-limited random roll, pitch, yaw and vertical
// motion excited by the wheels rolling over the terrain. It is a function of the wheel travel w
// (path length driven plus the wheels' arc in turns in place), not of time: the ground profile is
// spatial, so the temporal band scales with speed (f = v / λ) and the body is still at a standstill.
// Each channel is a sum of sinusoids in w with seeded random phases and frequencies evenly spaced
// over the band at the reference speed; amplitudes fall as 1/f, the displacement PSD ∝ n^−2 of
// ISO 8608 ground profiles (Dodds & Robson 1973), scaled so the RMS is the configured one. The
// derivatives are analytic, so pose, IMU and ground truth stay exactly consistent.
//
// Default magnitudes: roll/pitch 0.1°, yaw 0.03°, height 1 mm RMS over 1-10 Hz at 0.2 m/s, i.e.
// ~2°/s gyro and ~0.8 m/s² vertical accelerometer RMS while driving. Wheel-terrain vibration of
// rovers is structure-borne body motion with most energy below ~15 Hz at these speeds (Brooks &
// Iagnemma 2005, IEEE T-RO 21(6) 1185-1191). The magnitudes are an estimate in that range for a
// slow rover on compact gravel, NOT fitted to a published rover IMU log; scale them per terrain
// with roughness_scale.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "terrain/config_fields.h"
#include "sim/motion/bspline.h"

namespace regolith::sim {

struct VibrationConfig {
  bool enabled = true;
  double roll_pitch_rms_rad = 0.00175;  ///< RMS of roll and of pitch (0.1°) [rad]
  double yaw_rms_rad = 0.0005;          ///< RMS of yaw (0.03°) [rad]
  double vertical_rms_m = 0.001;        ///< RMS of the body height [m]
  double band_min_hz = 1.0;            ///< lowest frequency at the reference speed [Hz]
  double band_max_hz = 10.0;           ///< highest frequency at the reference speed [Hz]
  double reference_speed_mps = 0.2;    ///< speed at which the band holds (scales with speed) [m/s]
  double roughness_scale = 1.0;        ///< multiplies every RMS: terrain roughness vs the default's [-]
  int components = 64;                 ///< sinusoids per channel [-]
  uint64_t seed = 0;                   ///< phases; `regolith simulate` sets the scenario seed [-]
  /// `seed` is not listed: a scenario derives it from its own seed.
  template <class V>
  void VisitFields(V& v) {
    using terrain::config::Bound;
    v.Flag("enabled", enabled, "ride vibration added to the body pose (images, IMU and truth)");
    v.Angle("roll_pitch_rms_deg", roll_pitch_rms_rad, Bound::Closed(0.0, 5.0), "RMS of roll and of pitch");
    v.Angle("yaw_rms_deg", yaw_rms_rad, Bound::Closed(0.0, 5.0), "RMS of yaw");
    v.Num("vertical_rms_m", vertical_rms_m, "m", Bound::Closed(0.0, 0.1), "RMS of the body height");
    v.Num("band_min_hz", band_min_hz, "Hz", Bound::Positive(), "lowest frequency at the reference speed");
    v.Num("band_max_hz", band_max_hz, "Hz", Bound::Closed(1e-3, 100.0), "highest frequency at the reference speed (> band_min_hz)");
    v.Num("reference_speed_mps", reference_speed_mps, "m/s", Bound::Positive(), "speed at which the band holds (scales with speed)");
    v.Num("roughness_scale", roughness_scale, "-", Bound::NonNegative(), "multiplies every RMS: terrain roughness vs the default's");
    v.Num("components", components, "-", Bound::Closed(1, 1024), "sinusoids per channel");
  }
  bool IsValid(std::string* why) const;  ///< bounds + band_max_hz > band_min_hz
};

/// Channel offsets (kinematics.h PoseChannel order: x, y, z, yaw, pitch, roll) and their first two
/// derivatives with respect to the wheel travel w [m].
class RideVibration {
 public:
  explicit RideVibration(const VibrationConfig& config);
  /// Offsets at wheel travel w and d/dw, d²/dw² (x and y channels stay 0).
  void At(double w, motion::Vector6d* q, motion::Vector6d* dq_dw, motion::Vector6d* d2q_dw2) const;
  bool enabled() const { return enabled_; }

 private:
  bool enabled_ = false;
  std::vector<double> wavenumber_;                 // 2π f_i / v_ref [rad/m]
  std::vector<double> weight_;                     // f_min / f_i [-]
  std::vector<std::array<double, 4>> phase_;       // per component: z, yaw, pitch, roll [rad]
  std::array<double, 4> amplitude_{};              // per channel: z [m], yaw, pitch, roll [rad]
};

}  // namespace regolith::sim
