// The incremental voxel accumulator equals pcl::VoxelGrid on the union of the added clouds.
#include <gtest/gtest.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/common/transforms.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <random>

#include "slam/submap/voxel_accumulator.h"

namespace regolith::slam {
namespace {

Cloud::Ptr RandomCloud(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-2.0f, 2.0f);
  std::uniform_int_distribution<int> grey(0, 255);
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < n; ++i) {
    pcl::PointXYZRGB p;
    p.x = coord(rng); p.y = coord(rng); p.z = 0.3f * coord(rng);
    p.r = p.g = p.b = static_cast<uint8_t>(grey(rng));
    cloud->push_back(p);
  }
  return cloud;
}

TEST(VoxelAccumulator, MatchesPclVoxelGridOnTheUnionOfClouds) {
  const double leaf = 0.1;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.3, -0.2, 0.05);
  T.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Cloud::Ptr a = RandomCloud(20000, 1), b = RandomCloud(20000, 2);
  VoxelAccumulator acc(leaf);
  acc.Add(*a, Eigen::Isometry3d::Identity());
  acc.Add(*b, T);
  const Cloud::Ptr ours = acc.Centroids();

  Cloud::Ptr all = std::make_shared<Cloud>(*a), b_moved = std::make_shared<Cloud>();
  pcl::transformPointCloud(*b, *b_moved, T.cast<float>().matrix());
  *all += *b_moved;
  pcl::VoxelGrid<pcl::PointXYZRGB> grid;
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setInputCloud(all);
  Cloud reference;
  grid.filter(reference);

  // Points within float round-off of a cell boundary may fall either way: allow 0.2 %.
  EXPECT_NEAR(static_cast<double>(ours->size()), static_cast<double>(reference.size()), 0.002 * reference.size());
  pcl::KdTreeFLANN<pcl::PointXYZRGB> tree;
  tree.setInputCloud(reference.makeShared());
  int matched = 0;
  for (const auto& p : *ours) {
    std::vector<int> idx(1);
    std::vector<float> sq(1);
    tree.nearestKSearch(p, 1, idx, sq);
    matched += sq[0] < 1e-8f && std::abs(int(reference[idx[0]].r) - int(p.r)) <= 1;
  }
  EXPECT_GT(matched, 0.995 * ours->size()) << "centroids and mean grey equal to pcl::VoxelGrid";
}

TEST(VoxelAccumulator, OnePointPerVoxelAndRejectsBadLeaf) {
  VoxelAccumulator acc(0.05);
  acc.Add(*RandomCloud(5000, 3), Eigen::Isometry3d::Identity());
  const Cloud::Ptr c = acc.Centroids();
  EXPECT_EQ(c->size(), acc.NumVoxels());
  EXPECT_THROW(VoxelAccumulator(0.0), std::invalid_argument);
}

// Issue 13: a voxel reaches the submap cloud only when min_frames frames observe it; many points
// of one frame in one voxel do not count as several observations.
TEST(VoxelAccumulator, KeepsOnlyVoxelsSeenByEnoughFrames) {
  auto point = [](float x, uint8_t grey) {
    pcl::PointXYZRGB p;
    p.x = x, p.y = 0.01f, p.z = 0.01f;
    p.r = p.g = p.b = grey;
    return p;
  };
  Cloud frame1, frame2, frame3;
  frame1.push_back(point(0.01f, 10));  // voxel A: frames 1, 2, 3
  frame1.push_back(point(0.02f, 10));
  frame1.push_back(point(0.21f, 10));  // voxel B: frame 1 only, but 3 points
  frame1.push_back(point(0.22f, 10));
  frame1.push_back(point(0.23f, 10));
  frame2.push_back(point(0.03f, 40));
  frame2.push_back(point(0.41f, 40));  // voxel C: frames 2, 3
  frame3.push_back(point(0.04f, 70));
  frame3.push_back(point(0.42f, 70));
  for (int min_frames : {1, 2, 3}) {
    VoxelAccumulator acc(0.05, min_frames);
    for (const Cloud* f : {&frame1, &frame2, &frame3}) acc.Add(*f, Eigen::Isometry3d::Identity());
    const size_t expected = min_frames == 1 ? 3u : min_frames == 2 ? 2u : 1u;
    const Cloud::Ptr c = acc.Centroids();
    ASSERT_EQ(c->size(), expected) << "min_frames " << min_frames;
    EXPECT_NEAR(c->front().x, (0.01f + 0.02f + 0.03f + 0.04f) / 4, 1e-6) << "voxel A keeps all its points";
    EXPECT_EQ(c->front().r, 33) << "mean grey of voxel A (10, 10, 40, 70)";
    acc.Clear();
    acc.Add(frame1, Eigen::Isometry3d::Identity());
    EXPECT_EQ(acc.Centroids()->size(), min_frames == 1 ? 2u : 0u) << "Clear restarts the frame count";
  }
  EXPECT_THROW(VoxelAccumulator(0.05, 0), std::invalid_argument);
}

}  // namespace
}  // namespace regolith::slam
