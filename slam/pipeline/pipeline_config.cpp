#include "slam/pipeline/pipeline_config.h"

namespace regolith::slam {
namespace {

bool Prefixed(bool ok, const char* stage, std::string* why) {
  if (!ok && why) *why = std::string(stage) + "." + *why;
  return ok;
}

}  // namespace

bool PipelineConfig::IsValid(std::string* why) const {
  std::string local;
  std::string* w = why ? why : &local;
  if (!Prefixed(depth.IsValid(w), "depth", w)) return false;
  if (!Prefixed(submap.IsValid(w), "submap", w)) return false;
  if (!Prefixed(candidates.IsValid(w), "candidates", w)) return false;
  if (!Prefixed(graph.IsValid(w), "graph", w)) return false;
  if (!(footprint_cell_m > 0.0)) {
    *w = "footprint_cell_m: " + std::to_string(footprint_cell_m) + " must be > 0";
    return false;
  }
  if (!(odometry_sigma_floor > 0.0)) {
    *w = "odometry_sigma_floor: " + std::to_string(odometry_sigma_floor) + " must be > 0";
    return false;
  }
  return true;
}

}  // namespace regolith::slam
