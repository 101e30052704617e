#include "slam/loop/match3d/keypoints.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/keypoints/iss_3d.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

namespace regolith::slam {

// Greedy non-maximum suppression: take the most curved remaining candidate, suppress every
// point within the radius, repeat. Equivalent to keeping local maxima, but stops early at
// max_keypoints and needs one radius search per kept point only.
std::vector<int> CurvatureKeypoints(const Cloud& cloud, const pcl::PointCloud<pcl::Normal>& normals,
                                    const Match3dFeatureConfig& config, const std::vector<bool>& allowed) {
  std::vector<int> candidates;
  for (size_t i = 0; i < normals.size(); ++i) {
    if (!allowed.empty() && !allowed[i]) continue;
    const float c = normals[i].curvature;
    if (std::isfinite(c) && c > config.min_curvature && std::isfinite(normals[i].normal_x)) {
      candidates.push_back(static_cast<int>(i));
    }
  }
  if (candidates.empty()) return {};
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&normals](int a, int b) { return normals[a].curvature > normals[b].curvature; });
  Cloud::Ptr shared(new Cloud(cloud));
  pcl::KdTreeFLANN<pcl::PointXYZRGB> tree;
  tree.setInputCloud(shared);
  std::vector<bool> suppressed(cloud.size(), false);
  std::vector<int> kept, neighbours;
  std::vector<float> dist2;
  for (int i : candidates) {
    if (suppressed[i]) continue;
    kept.push_back(i);
    if (static_cast<int>(kept.size()) >= config.max_keypoints) break;
    tree.radiusSearch(cloud[i], config.nms_radius_m, neighbours, dist2);
    for (int j : neighbours) suppressed[j] = true;
  }
  return kept;
}

std::vector<int> IssKeypoints(const Cloud& cloud, const pcl::PointCloud<pcl::Normal>& normals,
                              const Match3dFeatureConfig& config) {
  if (cloud.empty()) return {};
  Cloud::Ptr input(new Cloud(cloud));
  pcl::PointCloud<pcl::Normal>::Ptr input_normals(new pcl::PointCloud<pcl::Normal>(normals));
  pcl::ISSKeypoint3D<pcl::PointXYZRGB, pcl::PointXYZRGB, pcl::Normal> iss;
  iss.setInputCloud(input);
  iss.setNormals(input_normals);
  iss.setSalientRadius(config.iss_salient_radius_m);
  iss.setNonMaxRadius(config.nms_radius_m);
  iss.setThreshold21(config.iss_gamma);
  iss.setThreshold32(config.iss_gamma);
  iss.setMinNeighbors(5);
  iss.setNumberOfThreads(0);
  Cloud found;
  iss.compute(found);
  // ISS returns points, not indices: they are copies of input points, so look them up.
  pcl::KdTreeFLANN<pcl::PointXYZRGB> tree;
  tree.setInputCloud(input);
  std::vector<std::pair<float, int>> ranked;  // (λ-free ranking: curvature), index
  std::vector<int> nn(1);
  std::vector<float> d2(1);
  for (const auto& p : found.points) {
    if (tree.nearestKSearch(p, 1, nn, d2) == 1) ranked.emplace_back(normals[nn[0]].curvature, nn[0]);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<int> kept;
  for (const auto& [curvature, i] : ranked) {
    if (static_cast<int>(kept.size()) >= config.max_keypoints) break;
    kept.push_back(i);
  }
  return kept;
}

std::vector<bool> AboveLocalGround(const Cloud& cloud, const Match3dFeatureConfig& config) {
  using Cell = std::pair<int64_t, int64_t>;
  auto cell_of = [&config](const pcl::PointXYZRGB& p) {
    return Cell{static_cast<int64_t>(std::floor(p.x / config.ground_cell_m)),
                static_cast<int64_t>(std::floor(p.y / config.ground_cell_m))};
  };
  std::map<Cell, std::vector<float>> heights;
  for (const auto& p : cloud.points) heights[cell_of(p)].push_back(p.z);
  std::map<Cell, float> ground;
  for (auto& [cell, z] : heights) {
    const size_t k = z.size() / 10;  // 10th percentile: robust to the rocks standing in the cell
    std::nth_element(z.begin(), z.begin() + k, z.end());
    ground[cell] = z[k];
  }
  std::vector<bool> above(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    above[i] = cloud[i].z - ground[cell_of(cloud[i])] > config.obstacle_height_m;
  }
  return above;
}

}  // namespace regolith::slam
