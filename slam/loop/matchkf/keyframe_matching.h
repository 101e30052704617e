#pragma once
// Paper §IV-B step 3: ORB matches between two keyframes through the direct index (only
// features under the same vocabulary node are compared), kept when both have depth.
#include <Eigen/Core>
#include <vector>

#include "slam/loop/matchkf/keyframe_bow_cache.h"
#include "slam/submap/keyframe.h"

namespace regolith::slam {

/// One matched feature pair of keyframes k0 (older submap) and k1 (newer), both with depth.
struct Correspondence {
  int feature_k0 = -1;
  int feature_k1 = -1;
  Eigen::Vector3d p_k0 = Eigen::Vector3d::Zero();  ///< 3D point in k0's camera frame [m]
  Eigen::Vector2d uv_k1 = Eigen::Vector2d::Zero(); ///< pixel in k1 [px]
  Eigen::Vector3d p_k1 = Eigen::Vector3d::Zero();  ///< 3D point in k1's camera frame [m] (z₁ = its depth)
  int distance = 0;                                ///< Hamming distance [bits]
};

/// For every feature of k1, its nearest feature of k0 under the same direct-index node, kept if
/// ≤ max_hamming and (nn_ratio < 1) clearly better than the second nearest; one k0 feature
/// goes to one k1 feature (the nearer). Only pairs with depth in both keyframes are returned.
std::vector<Correspondence> MatchKeyframeFeatures(const Keyframe& k0, const KeyframeBow& words0, const Keyframe& k1,
                                                  const KeyframeBow& words1, int max_hamming, double nn_ratio);

}  // namespace regolith::slam
