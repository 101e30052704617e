// Parsing and validation of the renderer's config structs (renderer.h).
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/render/renderer.h"
#include "terrain/validation.h"

namespace regolith::sim {

namespace {
std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

using terrain::Fail;
}  // namespace

Brdf ParseBrdf(const std::string& name) {
  if (name == "lambert") return Brdf::kLambert;
  if (name == "oren_nayar") return Brdf::kOrenNayar;
  if (name == "lommel_seeliger") return Brdf::kLommelSeeliger;
  if (name == "hapke") return Brdf::kHapke;
  throw std::invalid_argument("unknown brdf '" + name + "' (lambert | oren_nayar | lommel_seeliger | hapke)");
}

std::string BrdfName(Brdf brdf) {
  switch (brdf) {
    case Brdf::kLambert: return "lambert";
    case Brdf::kOrenNayar: return "oren_nayar";
    case Brdf::kLommelSeeliger: return "lommel_seeliger";
    case Brdf::kHapke: return "hapke";
  }
  return "unknown";
}

bool Lighting::IsValid(std::string* why) const {
  constexpr double kToDeg = 180.0 / M_PI;
  if (!std::isfinite(sun_azimuth_rad))
    return Fail(why, "lighting: sun_azimuth must be finite, got " + std::to_string(sun_azimuth_rad));
  if (!(sun_elevation_rad > 0.0))
    return Fail(why, "lighting: sun_elevation " + Num(sun_elevation_rad * kToDeg) +
                         " deg <= 0: sun below the horizon");
  if (!(sun_elevation_rad <= M_PI / 2))
    return Fail(why, "lighting: sun_elevation " + Num(sun_elevation_rad * kToDeg) + " deg > 90");
  if (!(sun_angular_radius_rad >= 0.0 && sun_angular_radius_rad < 0.2))
    return Fail(why, "lighting: sun_angular_radius must be in [0, 0.2) rad, got " +
                         std::to_string(sun_angular_radius_rad));
  if (!std::isfinite(sky_ambient))
    return Fail(why, "lighting: sky_ambient must be finite, got " + std::to_string(sky_ambient));
  return true;
}

Eigen::Vector3d Lighting::SunDirectionWorld() const {
  // Azimuth clockwise from north (+y) towards east (+x).
  const double ce = std::cos(sun_elevation_rad);
  return Eigen::Vector3d(std::sin(sun_azimuth_rad) * ce, std::cos(sun_azimuth_rad) * ce,
                         std::sin(sun_elevation_rad));
}

bool RenderConfig::IsValid(std::string* why) const {
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples_per_pixel))));
  if (samples_per_pixel < 1 || side * side != samples_per_pixel || side > 8)
    return Fail(why, "render: samples_per_pixel must be a square 1, 4, 9, ... 64, got " +
                         std::to_string(samples_per_pixel));
  if (soft_shadow_samples < 1 || soft_shadow_samples > 64)
    return Fail(why, "render: soft_shadow_samples must be in [1, 64], got " + std::to_string(soft_shadow_samples));
  const SensorConfig& s = sensor;
  if (!(s.full_well_e > 0.0)) return Fail(why, "sensor: full_well_e must be > 0, got " + std::to_string(s.full_well_e));
  if (!(s.read_noise_e >= 0.0)) return Fail(why, "sensor: read_noise_e must be >= 0, got " + std::to_string(s.read_noise_e));
  if (!(s.gamma > 0.0)) return Fail(why, "sensor: gamma must be > 0, got " + std::to_string(s.gamma));
  if (!(s.exposure > 0.0)) return Fail(why, "sensor: exposure must be > 0, got " + std::to_string(s.exposure));
  if (!(s.vignetting >= 0.0 && s.vignetting <= 1.0))
    return Fail(why, "sensor: vignetting must be in [0, 1], got " + std::to_string(s.vignetting));
  if (!(s.mtf50_cycles_px == 0.0 || (s.mtf50_cycles_px >= 0.05 && s.mtf50_cycles_px <= 0.5)))
    return Fail(why, "sensor: mtf50_cycles_px must be 0 (off) or in [0.05, 0.5], got " + Num(s.mtf50_cycles_px));
  if (!(s.saturation_time_s > 0.0))
    return Fail(why, "sensor: saturation_time_s must be > 0, got " + Num(s.saturation_time_s));
  if (!(s.min_exposure_s > 0.0 && s.max_exposure_s >= s.min_exposure_s && s.max_exposure_s <= 1.0))
    return Fail(why, "sensor: need 0 < min_exposure_s <= max_exposure_s <= 1 s, got " + Num(s.min_exposure_s) +
                         ", " + Num(s.max_exposure_s));
  if (!(s.exposure_time_constant_s >= 0.0 && std::isfinite(s.exposure_time_constant_s)))
    return Fail(why, "sensor: exposure_time_constant_s must be >= 0, got " + Num(s.exposure_time_constant_s));
  if (s.motion_blur_max_taps < 2 || s.motion_blur_max_taps > 256)
    return Fail(why, "sensor: motion_blur_max_taps must be in [2, 256], got " + std::to_string(s.motion_blur_max_taps));
  return brdf_params.IsValid(why);
}

}  // namespace regolith::sim
