#pragma once
// Keypoint detection on a cloud with normals (paper §IV-A): PCA curvature λ0/(λ0+λ1+λ2) above
// a threshold with non-maximum suppression, or pcl::ISSKeypoint3D; optionally only on points
// well above the local ground (the paper's segmented obstacles in the lab).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

#include "slam/frontend/stereo_depth.h"
#include "slam/loop/match3d/match3d_config.h"

namespace regolith::slam {

/// Indices into `cloud` of points whose curvature is above the threshold and maximal within
/// the NMS radius, most curved first, at most max_keypoints; only where `allowed` (empty: all).
std::vector<int> CurvatureKeypoints(const Cloud& cloud, const pcl::PointCloud<pcl::Normal>& normals,
                                    const Match3dFeatureConfig& config, const std::vector<bool>& allowed = {});

/// Indices into `cloud` of ISS keypoints (salient radius, non-max radius = nms_radius_m).
std::vector<int> IssKeypoints(const Cloud& cloud, const pcl::PointCloud<pcl::Normal>& normals,
                              const Match3dFeatureConfig& config);

/// Per point: is it more than obstacle_height_m above the ground level of its ground cell
/// (the 10th percentile of z in the cell; submap frame is gravity aligned, z up)?
std::vector<bool> AboveLocalGround(const Cloud& cloud, const Match3dFeatureConfig& config);

}  // namespace regolith::slam
