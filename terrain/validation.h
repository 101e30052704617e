#pragma once
// The one IsValid helper of the simulator layers (terrain and sim; the SLAM core has its own,
// slam/common/config_bound.h, because slam/ never includes terrain/).
#include <string>

namespace regolith::terrain {

/// For IsValid: writes `message` to *why (if given) and returns false.
inline bool Fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}

}  // namespace regolith::terrain
