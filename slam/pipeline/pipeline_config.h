#pragma once
// Every stage's config, nested (DESIGN.md §3). The values in effect go into every output.
#include <string>

#include "slam/backend/pose_graph.h"
#include "slam/frontend/stereo_depth.h"
#include "slam/loop/candidates.h"
#include "slam/loop/loop_matcher.h"
#include "slam/submap/submap_builder.h"

namespace regolith::slam {

struct PipelineConfig {
  StereoDepthConfig depth;                 ///< SGM stereo depth and the per-frame cloud
  SubmapBuilderConfig submap;              ///< submap and keyframe triggers
  CandidateConfig candidates;              ///< overlap scoring of submap pairs
  double footprint_cell_m = 0.25;          ///< voxel of the submap footprint used for overlap [m]
  PoseGraphConfig graph;                   ///< Ceres pose graph
  MatchingStrategy matching = MatchingStrategy::kNone;  ///< which matchers run on candidates
  double odometry_sigma_floor = 1e-4;      ///< added σ on odometry edges so Σ stays invertible [rad, m]
  bool IsValid(std::string* why) const;
};

}  // namespace regolith::slam
