#pragma once
// Incremental voxel filter for submap clouds. It gives the same result as pcl::VoxelGrid on
// the union of all added clouds (one centroid per occupied cell of the grid aligned at
// multiples of the leaf size, colour averaged), but costs O(new points) per frame instead of
// re-filtering the whole submap cloud, which keeps submap building within the frame budget.
#include <cstdint>
#include <unordered_map>

#include "slam/frontend/stereo_depth.h"

namespace regolith::slam {

class VoxelAccumulator {
 public:
  explicit VoxelAccumulator(double leaf_m);  ///< leaf edge length [m], > 0

  /// Adds `cloud` transformed by T_dst_src (points of frame src into the accumulator frame).
  void Add(const Cloud& cloud, const Eigen::Isometry3d& T_dst_src);
  /// One point per occupied voxel (centroid, mean grey), sorted by voxel index.
  Cloud::Ptr Centroids() const;
  size_t NumVoxels() const { return voxels_.size(); }
  void Clear() { voxels_.clear(); }

 private:
  struct Sum {
    double x = 0.0, y = 0.0, z = 0.0, r = 0.0, g = 0.0, b = 0.0;
    uint32_t n = 0;
  };
  double inv_leaf_;
  std::unordered_map<uint64_t, Sum> voxels_;
};

}  // namespace regolith::slam
