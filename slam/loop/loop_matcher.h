#pragma once
// The interface the loop-closing matchers plug into (DESIGN.md §4 loop/match3d, loop/matchkf):
// given a candidate pair of submaps and the prior on their relative pose, a matcher returns a
// value that either carries the inter-submap constraint or says which check rejected it.
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "slam/common/se3.h"
#include "slam/loop/candidates.h"
#include "slam/submap/submap.h"

namespace regolith::slam {

enum class MatchingStrategy { kNone, k3d, kKf, kBoth };
/// "none" | "3d" | "kf" | "both"; throws std::invalid_argument naming the value otherwise.
MatchingStrategy ParseMatchingStrategy(const std::string& name);
std::string ToString(MatchingStrategy strategy);

/// What a keyframe ("kf") constraint rests on, for match images (paper Fig. 1): the two
/// keyframes and the feature pairs that passed RANSAC and the depth check.
struct KeyframeEvidence {
  int query_keyframe_id = -1;  ///< Keyframe::id in the newer submap
  int match_keyframe_id = -1;  ///< Keyframe::id in the older submap
  std::vector<std::pair<int, int>> features;  ///< (query keypoint index, match keypoint index)
};

/// Outcome of one matcher on one candidate pair.
struct MatchResult {
  bool accepted = false;
  std::string reason;        ///< the check that rejected it (empty when accepted)
  std::string modality;      ///< "3d" or "kf"
  /// The measured relative pose of the older submap in the newer one, and its covariance
  /// (se3.h convention) — valid when accepted.
  Eigen::Isometry3d T_query_match = Eigen::Isometry3d::Identity();
  /// Must be set when accepted: the NaN default makes a forgotten covariance a rejection.
  Matrix6d cov = Matrix6d::Constant(std::numeric_limits<double>::quiet_NaN());
  double score = 0.0;        ///< matcher-specific quality (fitness, inlier ratio) [-]
  KeyframeEvidence evidence; ///< set by the kf matcher when accepted
  /// The matcher's measured quantities ("votes=87 overlap=0.32 ..."), accepted or not, so that
  /// constraints.csv shows how close each pair came to each threshold. Free-form, for people.
  std::string details;
};

class LoopMatcher {
 public:
  virtual ~LoopMatcher() = default;
  virtual std::string Modality() const = 0;
  /// Called once for every submap when it is closed, before any candidate that involves it:
  /// per-submap features (normals, keypoints, descriptors, BoW vectors) are computed here and
  /// cached, never per pair. Matchers may share their cache (std::shared_ptr) across instances,
  /// since `regolith run` feeds several strategies' back ends the same submaps.
  virtual void OnSubmapClosed(const Submap& submap) { (void)submap; }
  /// `prior` is T_query_match from the current graph estimate with its relative covariance.
  virtual MatchResult Match(const Submap& query, const Submap& match, const UncertainPose& prior) = 0;
};

}  // namespace regolith::slam
