#pragma once
// Incremental voxel filter for submap clouds. It gives the same result as pcl::VoxelGrid on
// the union of all added clouds (one centroid per occupied cell of the grid aligned at
// multiples of the leaf size, colour averaged), but costs O(new points) per frame instead of
// re-filtering the whole submap cloud, which keeps submap building within the frame budget.
// Each voxel also counts the frames (Add calls) that put a point into it: Centroids keeps only
// voxels seen by at least `min_frames` of them, so a single frame's outliers never reach the
// matchers while surfaces seen from several poses stay.
#include <cstdint>
#include <unordered_map>

#include "slam/frontend/stereo_depth.h"

namespace regolith::slam {

class VoxelAccumulator {
 public:
  /// leaf edge length [m] > 0; a voxel is output when at least min_frames ≥ 1 frames observe it.
  explicit VoxelAccumulator(double leaf_m, int min_frames = 1);

  /// Adds one frame's `cloud` transformed by T_dst_src (points of frame src into the accumulator frame).
  void Add(const Cloud& cloud, const Eigen::Isometry3d& T_dst_src);
  /// One point per voxel observed by ≥ min_frames frames (centroid, mean grey), sorted by voxel index.
  Cloud::Ptr Centroids() const;
  size_t NumVoxels() const { return voxels_.size(); }
  void Clear() {
    voxels_.clear();
    frames_added_ = 0;
  }

 private:
  struct Sum {
    double x = 0.0, y = 0.0, z = 0.0, r = 0.0, g = 0.0, b = 0.0;
    uint32_t n = 0;            ///< points
    uint32_t frames = 0;       ///< frames with a point in the voxel
    uint32_t last_frame = 0;   ///< 1-based index of the last such frame
  };
  double inv_leaf_;
  uint32_t min_frames_;
  uint32_t frames_added_ = 0;
  std::unordered_map<uint64_t, Sum> voxels_;
};

}  // namespace regolith::slam
