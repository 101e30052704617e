#pragma once
// Surface reflectance models: radiance leaving a surface per unit solar irradiance (measured on a
// plane facing the sun), i.e. L / E_sun = f_r · cos(i). DESIGN.md §4 sim/ (BRDF selectable).
#include <string>

#include "terrain/config_fields.h"

namespace regolith::sim {

enum class Brdf;

struct BrdfParams {
  double oren_nayar_sigma_rad = 0.35;  ///< Oren–Nayar facet slope standard deviation [rad]
  double hapke_b0 = 1.0;   ///< Hapke opposition surge amplitude B0 (lunar regolith ~1) [-]
  double hapke_h = 0.06;   ///< Hapke opposition surge width h (lunar ~0.06) [-]
  double hapke_hg_b = 0.25;  ///< Henyey–Greenstein asymmetry, > 0 = backscattering [-]
  template <class V>
  void VisitFields(V& v) {
    using terrain::config::Bound;
    v.Angle("oren_nayar_sigma_deg", oren_nayar_sigma_rad, Bound::ClosedOpen(0.0, terrain::config::RadToDeg(1.5)),
            "Oren-Nayar facet slope standard deviation");
    v.Num("hapke_b0", hapke_b0, "-", Bound::NonNegative(), "Hapke opposition surge amplitude B0 (lunar regolith ~1)");
    v.Num("hapke_h", hapke_h, "-", Bound::Positive(), "Hapke opposition surge width h (lunar ~0.06)");
    v.Num("hapke_hg_b", hapke_hg_b, "-", Bound::Open(-1.0, 1.0), "Henyey-Greenstein asymmetry, > 0 = backscattering");
  }
  bool IsValid(std::string* why) const;  ///< = config::Validate
};

/// Geometry of one shading point: cosines against the unit normal and the sun-viewer angle.
struct ShadeGeometry {
  float cos_i;      ///< n · l (l = towards the sun), > 0 when lit
  float cos_e;      ///< n · v (v = towards the viewer), > 0 when visible
  float cos_g;      ///< l · v, cosine of the phase angle g
};

/// Precomputed constants of a BRDF so the per-pixel call is a few flops.
class Reflectance {
 public:
  Reflectance(Brdf brdf, const BrdfParams& params);
  /// L / E_sun for a surface of the given albedo (normal albedo for Lambert/Oren–Nayar,
  /// mapped to a single-scattering albedo for the photometric models); 0 when cos_i <= 0.
  float Eval(float albedo, const ShadeGeometry& g) const;

 private:
  Brdf brdf_;
  BrdfParams params_;
  float on_a_, on_b_;  // Oren–Nayar A and B
};

}  // namespace regolith::sim
