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

const terrain::config::EnumNames<Brdf>& BrdfNames() {
  static const terrain::config::EnumNames<Brdf> names = {{"lambert", Brdf::kLambert},
                                                         {"oren_nayar", Brdf::kOrenNayar},
                                                         {"lommel_seeliger", Brdf::kLommelSeeliger},
                                                         {"hapke", Brdf::kHapke}};
  return names;
}

Brdf ParseBrdf(const std::string& name) {
  for (const auto& [text, brdf] : BrdfNames()) {
    if (name == text) return brdf;
  }
  throw std::invalid_argument("unknown brdf '" + name + "' (lambert | oren_nayar | lommel_seeliger | hapke)");
}

std::string BrdfName(Brdf brdf) {
  for (const auto& [text, b] : BrdfNames()) {
    if (b == brdf) return text;
  }
  return "unknown";
}

bool Lighting::IsValid(std::string* why) const { return terrain::config::Validate(*this, why); }

Eigen::Vector3d Lighting::SunDirectionWorld() const {
  // Azimuth clockwise from north (+y) towards east (+x).
  const double ce = std::cos(sun_elevation_rad);
  return Eigen::Vector3d(std::sin(sun_azimuth_rad) * ce, std::cos(sun_azimuth_rad) * ce,
                         std::sin(sun_elevation_rad));
}

const terrain::config::EnumNames<ShadowMode>& RenderConfig::ShadowModeNames() {
  static const terrain::config::EnumNames<ShadowMode> names = {{"sun_map", ShadowMode::kSunMap}, {"rays", ShadowMode::kRays}};
  return names;
}

bool SensorConfig::IsValid(std::string* why) const {
  if (!terrain::config::Validate(*this, why)) return false;
  if (!(mtf50_cycles_px == 0.0 || mtf50_cycles_px >= 0.05))
    return Fail(why, "mtf50_cycles_px: " + Num(mtf50_cycles_px) + " must be 0 (perfect optics) or in [0.05, 0.5]");
  if (!(max_exposure_s >= min_exposure_s))
    return Fail(why, "max_exposure_s: " + Num(max_exposure_s) + " must be >= min_exposure_s (" + Num(min_exposure_s) + ")");
  return true;
}

bool RenderConfig::IsValid(std::string* why) const {
  if (!terrain::config::Validate(*this, why)) return false;
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples_per_pixel))));
  if (side * side != samples_per_pixel)
    return Fail(why, "spp: " + std::to_string(samples_per_pixel) + " must be a square: 1, 4, 9, ... 64");
  return true;
}

}  // namespace regolith::sim
