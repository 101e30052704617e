// Parsing and validation of the renderer's config structs (renderer.h).
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/render/renderer.h"

namespace regolith::sim {

namespace {
std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool Fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}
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
  return brdf_params.IsValid(why);
}

}  // namespace regolith::sim
