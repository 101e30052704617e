#include "sim/render/shading.h"

#include <algorithm>
#include <cmath>

#include "sim/render/renderer.h"

namespace regolith::sim {

namespace {

constexpr float kInvPi = 0.318309886f;

/// Hapke's closed-form approximation of the Chandrasekhar H-function (Hapke 1981, Eq. 13).
inline float HapkeH(float x, float gamma) { return (1.0f + 2.0f * x) / (1.0f + 2.0f * gamma * x); }

}  // namespace

bool BrdfParams::IsValid(std::string* why) const { return terrain::config::Validate(*this, why); }

Reflectance::Reflectance(Brdf brdf, const BrdfParams& params) : brdf_(brdf), params_(params) {
  const double s2 = params.oren_nayar_sigma_rad * params.oren_nayar_sigma_rad;
  on_a_ = static_cast<float>(1.0 - 0.5 * s2 / (s2 + 0.33));  // Oren & Nayar 1994, qualitative model
  on_b_ = static_cast<float>(0.45 * s2 / (s2 + 0.09));
}

float Reflectance::Eval(float albedo, const ShadeGeometry& g) const {
  const float mu0 = g.cos_i, mu = std::max(g.cos_e, 1e-4f);
  if (mu0 <= 0.0f) return 0.0f;
  switch (brdf_) {
    case Brdf::kLambert:
      return albedo * kInvPi * mu0;
    case Brdf::kOrenNayar: {
      // cos(phi_i - phi_r) from the projections of l and v onto the tangent plane.
      const float si = std::sqrt(std::max(0.0f, 1.0f - mu0 * mu0)), se = std::sqrt(std::max(0.0f, 1.0f - mu * mu));
      const float cos_phi = (si > 1e-4f && se > 1e-4f) ? (g.cos_g - mu0 * mu) / (si * se) : 0.0f;
      // alpha = max(theta_i, theta_r), beta = min: sin(alpha) tan(beta).
      const float sin_alpha = std::max(si, se), tan_beta = mu0 > mu ? si / mu0 : se / mu;
      return albedo * kInvPi * mu0 * (on_a_ + on_b_ * std::max(0.0f, cos_phi) * sin_alpha * tan_beta);
    }
    case Brdf::kLommelSeeliger:
      // Single scattering of a particulate medium, L/E ∝ mu0/(mu0+mu) (no limb darkening);
      // normalised so that mu0 = mu = 1 gives the Lambert radiance of the same albedo.
      return albedo * kInvPi * 2.0f * mu0 / (mu0 + mu);
    case Brdf::kHapke: {
      // Hapke (1981/1986) bidirectional reflectance with the shadow-hiding opposition effect:
      // r = w/(4π) · mu0/(mu0+mu) · [(1 + B(g)) P(g) + H(mu0) H(mu) − 1],
      // B(g) = B0 / (1 + tan(g/2)/h), P = Henyey–Greenstein, w a single-scattering albedo.
      const float w = std::min(0.95f, 2.5f * albedo);  // crude monotone map from normal albedo
      const float gamma = std::sqrt(1.0f - w);
      const float cg = std::clamp(g.cos_g, -1.0f, 1.0f);
      const float tan_half = std::sqrt(std::max(0.0f, (1.0f - cg) / (1.0f + cg + 1e-6f)));
      const float B = static_cast<float>(params_.hapke_b0) / (1.0f + tan_half / static_cast<float>(params_.hapke_h));
      const float b = static_cast<float>(params_.hapke_hg_b);
      const float denom = 1.0f - 2.0f * b * cg + b * b;
      const float P = (1.0f - b * b) / (denom * std::sqrt(denom));
      const float bracket = (1.0f + B) * P + HapkeH(mu0, gamma) * HapkeH(mu, gamma) - 1.0f;
      return w * 0.25f * kInvPi * mu0 / (mu0 + mu) * bracket;
    }
  }
  return 0.0f;
}

}  // namespace regolith::sim
