#include "slam/submap/voxel_accumulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace regolith::slam {
namespace {

constexpr int64_t kBias = int64_t{1} << 20;  // 21 bits per axis: ±1M voxels (±52 km at 5 cm)

uint64_t Key(float x, float y, float z, double inv_leaf) {
  auto axis = [&](float c) {
    const int64_t i = static_cast<int64_t>(std::floor(c * inv_leaf)) + kBias;
    return static_cast<uint64_t>(std::clamp<int64_t>(i, 0, 2 * kBias - 1));
  };
  // Packed with z slowest (as pcl::VoxelGrid orders its cells).
  return (axis(z) << 42) | (axis(y) << 21) | axis(x);
}

}  // namespace

VoxelAccumulator::VoxelAccumulator(double leaf_m, int min_frames) {
  if (!(leaf_m > 0.0) || min_frames < 1) {
    std::ostringstream os;
    os << "VoxelAccumulator: need leaf_m > 0 and min_frames >= 1, got " << leaf_m << " m, " << min_frames;
    throw std::invalid_argument(os.str());
  }
  inv_leaf_ = 1.0 / leaf_m;
  min_frames_ = static_cast<uint32_t>(min_frames);
}

void VoxelAccumulator::Add(const Cloud& cloud, const Eigen::Isometry3d& T_dst_src) {
  const Eigen::Affine3f T = T_dst_src.cast<float>();
  const uint32_t frame = ++frames_added_;
  for (const auto& p_src : cloud) {
    const Eigen::Vector3f p = T * p_src.getVector3fMap();
    if (!p.allFinite()) continue;
    Sum& s = voxels_[Key(p.x(), p.y(), p.z(), inv_leaf_)];
    s.x += p.x(); s.y += p.y(); s.z += p.z();
    s.r += p_src.r; s.g += p_src.g; s.b += p_src.b;
    ++s.n;
    if (s.last_frame != frame) {
      s.last_frame = frame;
      ++s.frames;
    }
  }
}

Cloud::Ptr VoxelAccumulator::Centroids() const {
  std::vector<uint64_t> keys;
  keys.reserve(voxels_.size());
  for (const auto& kv : voxels_) {
    if (kv.second.frames >= min_frames_) keys.push_back(kv.first);
  }
  std::sort(keys.begin(), keys.end());  // deterministic output order
  auto cloud = std::make_shared<Cloud>();
  cloud->reserve(keys.size());
  for (uint64_t key : keys) {
    const Sum& s = voxels_.at(key);
    const double inv_n = 1.0 / s.n;
    pcl::PointXYZRGB p;
    p.x = static_cast<float>(s.x * inv_n);
    p.y = static_cast<float>(s.y * inv_n);
    p.z = static_cast<float>(s.z * inv_n);
    p.r = static_cast<uint8_t>(std::lround(s.r * inv_n));
    p.g = static_cast<uint8_t>(std::lround(s.g * inv_n));
    p.b = static_cast<uint8_t>(std::lround(s.b * inv_n));
    cloud->push_back(p);
  }
  return cloud;
}

}  // namespace regolith::slam
