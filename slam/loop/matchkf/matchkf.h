#pragma once
// The keyframe loop matcher (DESIGN.md §4 loop/matchkf), paper §IV-B steps 1–8:
//  1–2  BoW: per keyframe of the newer submap the best of the older one, window-of-3 and
//       global-threshold checks (bow_selection.h);
//  3–6  ORB matches with depth, P3P-RANSAC, depth coherence, refinement (keyframe_pose.h);
//  7    the induced submap transform T_s1_s0 = T_s1_k1 · T_k1_k0 · T_s0_k0⁻¹ and its roll/pitch;
//  8    the constraint for the pose graph: the induced submap edge with the covariance
//       propagated to first order through the three factors (se3.h Compose/Inverse), rejected
//       as uncertain when its worst 1σ exceeds max_sigma_rotation_deg or max_sigma_position_m.
//       It fits the LoopMatcher interface, and the graph keeps one node per submap; the paper's
//       alternative (keyframe nodes + keyframe-in-submap edges + the inter-keyframe edge) is,
//       to first order, the same information once the keyframe nodes are marginalised.
// Rejections carry bow_window, bow_global_threshold, too_few_matches, pnp_inliers,
// depth_coherence, refinement_not_converged, roll_pitch or uncertain (the furthest step any pair
// reached).
// MatchResult::details: "keyframes=Q/M selected=N verified=V", then for the pair accepted or gone
// furthest " pair=K1/K0 score=S matches=.. inliers=.. coherent=..", and " roll_deg=.. pitch_deg=..
// sigma_rot_deg=.. sigma_pos_m=.." once its pose was refined (keyframe ids; score is the BoW L1
// score; the sigmas are the constraint's worst 1σ).
#include <memory>
#include <string>

#include "slam/loop/loop_matcher.h"
#include "slam/loop/matchkf/bow_selection.h"
#include "slam/loop/matchkf/keyframe_bow_cache.h"
#include "slam/loop/matchkf/keyframe_pose.h"
#include "slam/loop/matchkf/matchkf_config.h"

namespace regolith::slam {

/// Roll and pitch [rad] of a rotation (z-y-x Euler angles; yaw is free on gravity-aligned frames).
Eigen::Vector2d RollPitch(const Eigen::Matrix3d& R);

class KfMatcher final : public LoopMatcher {
 public:
  /// `cache` must be configured (KeyframeBowCache::Configure); throws std::invalid_argument
  /// for an invalid config.
  KfMatcher(const MatchKfConfig& config, std::shared_ptr<KeyframeBowCache> cache);
  std::string Modality() const override { return "kf"; }
  void OnSubmapClosed(const Submap& submap) override { cache_->AddSubmap(submap); }
  /// `query` is the newer submap (s1), `match` the older (s0). The prior is not used: §IV-B
  /// verifies appearance and geometry only.
  MatchResult Match(const Submap& query, const Submap& match, const UncertainPose& prior) override;
  const GlobalScoreThreshold& global_threshold() const { return global_; }

 private:
  struct PairScore {
    int k1 = -1;  ///< index of the newer submap's keyframe
    int k0 = -1;  ///< index of the older submap's keyframe
    double score = 0.0;
  };
  std::vector<PairScore> SelectPairs(const Submap& query, const Submap& match, std::string* reason);
  MatchResult VerifyPair(const Submap& query, const Submap& match, const PairScore& pair) const;

  MatchKfConfig config_;
  std::shared_ptr<KeyframeBowCache> cache_;
  GlobalScoreThreshold global_;  ///< s_min/s_max of this matcher's evaluations only
};

/// The `kf` matcher of the factory: configures `cache` from config (vocabulary file, direct
/// index level) on first use and shares it.
std::unique_ptr<LoopMatcher> MakeKfMatcher(const MatchKfConfig& config, std::shared_ptr<KeyframeBowCache> cache);

}  // namespace regolith::slam
