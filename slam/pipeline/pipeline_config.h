#pragma once
// Every stage's config, nested (DESIGN.md §3). The values in effect go into every output.
#include <stdexcept>
#include <string>

#include "slam/backend/pose_graph.h"
#include "slam/frontend/stereo_depth.h"
#include "slam/loop/candidates.h"
#include "slam/loop/loop_matcher.h"
#include "slam/loop/match3d/match3d_config.h"
#include "slam/loop/matchkf/matchkf_config.h"
#include "slam/submap/submap_builder.h"

namespace regolith::slam {

struct PipelineConfig {
  StereoDepthConfig depth;                 ///< SGM stereo depth and the per-frame cloud
  SubmapBuilderConfig submap;              ///< submap and keyframe triggers
  CandidateConfig candidates;              ///< overlap scoring of submap pairs
  double footprint_cell_m = 0.25;          ///< voxel of the submap footprint used for overlap [m]
  PoseGraphConfig graph;                   ///< Ceres pose graph
  MatchingStrategy matching = MatchingStrategy::kNone;  ///< which matchers run on candidates
  /// σ added to the rotation block of every odometry edge, so that Σ stays invertible [rad]
  double odometry_rotation_sigma_floor_rad = 1e-4;
  /// σ added to the translation block of every odometry edge, so that Σ stays invertible [m]
  double odometry_translation_sigma_floor_m = 1e-4;
  Match3dConfig match3d;                   ///< the 3D-structure loop matcher (--matching 3d)
  MatchKfConfig matchkf;                   ///< the keyframe loop matcher, paper §IV-B (--matching kf)
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Enum("matching", matching,
           {{"none", MatchingStrategy::kNone}, {"3d", MatchingStrategy::k3d}, {"kf", MatchingStrategy::kKf},
            {"both", MatchingStrategy::kBoth}},
           "which matchers run on candidates");
    v.Sub("depth", depth);
    v.Sub("submap", submap);
    v.Sub("candidates", candidates);
    v.Num("footprint_cell_m", footprint_cell_m, "m", Bound::Positive(), "voxel of the submap footprint used for overlap");
    v.Sub("graph", graph);
    v.Sub("match3d", match3d);
    v.Sub("matchkf", matchkf);
    v.Num("odometry_rotation_sigma_floor_rad", odometry_rotation_sigma_floor_rad, "rad", Bound::Positive(),
          "σ added to the rotation block of every odometry edge, so that Σ stays invertible");
    v.Num("odometry_translation_sigma_floor_m", odometry_translation_sigma_floor_m, "m", Bound::Positive(),
          "σ added to the translation block of every odometry edge, so that Σ stays invertible");
  }
  bool IsValid(std::string* why) const { return config::Validate(*this, why) && match3d.IsValid(why); }
};

/// `config` itself when valid; otherwise throws std::invalid_argument("slam config: <why>").
inline const PipelineConfig& CheckedPipelineConfig(const PipelineConfig& config) {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument("slam config: " + why);
  return config;
}

}  // namespace regolith::slam
