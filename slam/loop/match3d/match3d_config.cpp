#include "slam/loop/match3d/match3d_config.h"

namespace regolith::slam {

bool Match3dConfig::IsValid(std::string* why) const {
  if (!config::Validate(*this, why)) return false;
  auto fail = [why](const std::string& what) {
    if (why) *why = what;
    return false;
  };
  if (overlap_dist_m > icp_max_corr_m) {
    return fail("overlap_dist_m: " + std::to_string(overlap_dist_m) + " must be <= icp_max_corr_m (" +
                std::to_string(icp_max_corr_m) + ")");
  }
  if (features.downsample_m > 0.0 && features.normal_radius_m < features.downsample_m) {
    return fail("features.normal_radius_m: must be >= features.downsample_m (a normal needs neighbours)");
  }
  return true;
}

}  // namespace regolith::slam
