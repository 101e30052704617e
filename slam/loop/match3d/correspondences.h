#pragma once
// CSHOT correspondences by nearest neighbour in descriptor space (paper §IV-A): every query
// keypoint's nearest match-submap descriptor, kept below a squared-distance threshold. The
// approximate index (FLANN hierarchical k-means trees, built once per submap) is the default; an exact
// kd-tree is the baseline (thousands of 1344-D descriptors: tens of seconds on 2 cores).
#include <pcl/correspondence.h>

#include <vector>

#include "slam/loop/match3d/submap_features.h"

namespace regolith::slam {

struct DescriptorMatches {
  /// index_query = match-submap keypoint (the Hough "model"), index_match = query-submap
  /// keypoint (the "scene"), distance = squared L2 descriptor distance.
  pcl::CorrespondencesPtr correspondences{new pcl::Correspondences};
  std::vector<int> nearest;  ///< per query keypoint: nearest match keypoint found, -1 if none
};

/// Nearest neighbours of `query`'s descriptors among `match`'s; exact = a fresh exact kd-tree
/// instead of match.index.
DescriptorMatches MatchDescriptors(const SubmapFeatures& query, const SubmapFeatures& match,
                                   const Match3dConfig& config, bool exact);

/// Fraction of query keypoints whose nearest neighbour agrees between two searches, among
/// those accepted (below threshold) by either [-]; 1 when neither accepted any.
double Agreement(const DescriptorMatches& a, const DescriptorMatches& b);

}  // namespace regolith::slam
