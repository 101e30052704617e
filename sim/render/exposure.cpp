#include "sim/render/exposure.h"

#include <cmath>

namespace regolith::sim {

void AutoExposure::Update(double metered_s, double dt_s) {
  if (!(metered_s > 0.0)) return;
  if (exposure_s_ <= 0.0) {
    exposure_s_ = metered_s;
    return;
  }
  const double k = tau_s_ > 0.0 ? 1.0 - std::exp(-std::max(dt_s, 0.0) / tau_s_) : 1.0;
  exposure_s_ = std::exp(std::log(exposure_s_) + k * (std::log(metered_s) - std::log(exposure_s_)));
}

}  // namespace regolith::sim
