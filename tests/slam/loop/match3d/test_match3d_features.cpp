// Issue 7: per-submap features of the 3D matcher (keypoints, descriptors, cache) and its config.
#include <gtest/gtest.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <cmath>

#include "slam/loop/match3d/feature_cache.h"
#include "slam/loop/match3d/keypoints.h"
#include "slam/loop/match3d/match3d_matcher.h"
#include "slam/pipeline/pipeline_config.h"
#include "tests/slam/loop/match3d/synthetic_submap.h"

namespace regolith::slam {
namespace {

using testing::RockyScene;

TEST(Match3dFeatures, KeypointsAreCurvedSuppressedAndHaveFiniteDescriptors) {
  const Match3dConfig config;
  const SubmapFeaturesPtr f = ComputeSubmapFeatures(0, *RockyScene(3), config);
  ASSERT_GT(f->size(), 20u);
  ASSERT_EQ(f->lrfs->size(), f->size());
  ASSERT_EQ(f->descriptors.size(), f->size() * kCshotSize);
  for (float v : f->descriptors) ASSERT_TRUE(std::isfinite(v)) << "NaN descriptors are dropped";
  EXPECT_LE(f->size(), static_cast<size_t>(f->detected_keypoints));
  const double r = config.features.nms_radius_m;
  for (size_t i = 0; i < f->size(); ++i)
    for (size_t j = i + 1; j < f->size(); ++j) {
      const double d = ((*f->keypoints)[i].getVector3fMap() - (*f->keypoints)[j].getVector3fMap()).norm();
      ASSERT_GT(d, r) << "keypoints " << i << " and " << j << " survive non-maximum suppression";
    }
}

TEST(Match3dFeatures, CurvatureKeypointsAboveThresholdMostCurvedFirst) {
  Match3dConfig config;
  const SubmapFeaturesPtr f = ComputeSubmapFeatures(0, *RockyScene(3), config);
  const std::vector<int> idx = CurvatureKeypoints(*f->cloud, *f->normals, config.features);
  ASSERT_GT(idx.size(), 20u);
  for (size_t k = 0; k < idx.size(); ++k) {
    EXPECT_GT((*f->normals)[idx[k]].curvature, config.features.min_curvature);
    if (k > 0) {
      EXPECT_LE((*f->normals)[idx[k]].curvature, (*f->normals)[idx[k - 1]].curvature);
    }
  }
  config.features.max_keypoints = 7;
  EXPECT_EQ(CurvatureKeypoints(*f->cloud, *f->normals, config.features).size(), 7u);
}

TEST(Match3dFeatures, ObstaclesOnlyKeepsKeypointsAboveTheLocalGround) {
  Match3dConfig config;
  config.features.obstacles_only = true;
  const SubmapFeaturesPtr f = ComputeSubmapFeatures(0, *RockyScene(3), config);
  ASSERT_GT(f->size(), 0u);
  EXPECT_LT(f->size(), ComputeSubmapFeatures(0, *RockyScene(3), Match3dConfig{})->size());
  // The ground of RockyScene undulates by ±4 cm, so a cell's ground level is at least −4 cm:
  // every obstacle keypoint stands obstacle_height_m above that.
  for (const auto& p : f->keypoints->points) EXPECT_GT(p.z, -0.04 + config.features.obstacle_height_m);
  const std::vector<bool> above = AboveLocalGround(*f->cloud, config.features);
  size_t n_above = 0;
  for (bool b : above) n_above += b;
  EXPECT_GT(n_above, 0u);
  EXPECT_LT(n_above, f->cloud->size() / 2) << "most of the scene is ground";
}

// lrf: world gives every keypoint the world axes in the submap frame: x_axis, y_axis, z_axis are
// R_submap_world·e_x, ·e_y, ·e_z (the rows of R_world_submap), so the frame is the same physical
// frame in every submap whatever its heading.
TEST(Match3dFeatures, WorldFramesAreTheWorldAxesInTheSubmapFrame) {
  Match3dConfig config;
  config.features.lrf = "world";
  const Eigen::Matrix3d R_world_submap =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const SubmapFeaturesPtr f = ComputeSubmapFeatures(0, *RockyScene(3), config, R_world_submap);
  ASSERT_GT(f->size(), 20u);
  ASSERT_EQ(f->lrfs->size(), f->size());
  const Eigen::Matrix3d R_submap_world = R_world_submap.transpose();
  for (const auto& rf : f->lrfs->points) {
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d expected = R_submap_world.col(axis);  // world axis `axis` in submap coordinates
      const Eigen::Vector3d actual(rf.rf[3 * axis], rf.rf[3 * axis + 1], rf.rf[3 * axis + 2]);
      ASSERT_LT((actual - expected).norm(), 1e-6) << "axis " << axis;
    }
  }
  for (float v : f->descriptors) ASSERT_TRUE(std::isfinite(v));
}

TEST(Match3dFeatures, IssAlternativeFindsKeypoints) {
  Match3dConfig config;
  config.features.keypoints = "iss";
  const SubmapFeaturesPtr f = ComputeSubmapFeatures(0, *RockyScene(3), config);
  EXPECT_GT(f->size(), 5u);
  EXPECT_TRUE(f->reason.empty());
}

TEST(Match3dFeatures, SharedCacheComputesEachSubmapOnce) {
  const Match3dConfig config;
  auto cache = std::make_shared<Match3dFeatureCache>();
  Match3dMatcher a(config, cache), b(config, cache);
  Submap s;
  s.id = 0;
  s.first_t_ns = 1, s.last_t_ns = 2;
  s.cloud = RockyScene(3);
  a.OnSubmapClosed(s);
  b.OnSubmapClosed(s);
  EXPECT_EQ(cache->computed(), 1) << "the second matcher reuses the first one's features";
  s.last_t_ns = 3;  // another submap with the same id (another run): recomputed
  b.OnSubmapClosed(s);
  EXPECT_EQ(cache->computed(), 2);
  Match3dConfig other = config;
  other.features.shot_radius_m = 0.3;
  Match3dMatcher c(other, cache);
  EXPECT_THROW(c.OnSubmapClosed(s), std::logic_error) << "features of other settings must not be shared";
}

// The cache takes the world frames from the submap's odometry origin.
TEST(Match3dFeatures, CachedWorldFramesComeFromTheSubmapOrigin) {
  Match3dConfig config;
  config.features.lrf = "world";
  Match3dFeatureCache cache;
  Submap s;
  s.id = 0;
  s.cloud = RockyScene(3);
  s.T_world_submap.linear() = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const SubmapFeaturesPtr f = cache.Get(s, config);
  ASSERT_GT(f->size(), 0u);
  const Eigen::Vector3d x_axis(f->lrfs->front().x_axis[0], f->lrfs->front().x_axis[1], f->lrfs->front().x_axis[2]);
  EXPECT_LT((x_axis - s.T_world_submap.linear().transpose().col(0)).norm(), 1e-6);
}

TEST(Match3dConfig, InvalidValuesNameTheirField) {
  PipelineConfig config;
  std::string why;
  EXPECT_TRUE(config.IsValid(&why)) << why;
  config.match3d.features.shot_radius_m = -1;
  EXPECT_FALSE(config.IsValid(&why));
  EXPECT_NE(why.find("match3d.features.shot_radius_m"), std::string::npos) << why;
  config = PipelineConfig{};
  config.match3d.icp = "ndt";
  EXPECT_FALSE(config.IsValid(&why));
  EXPECT_NE(why.find("match3d.icp"), std::string::npos) << why;
  config = PipelineConfig{};
  config.match3d.overlap_dist_m = 1.0;  // beyond icp_max_corr_m
  EXPECT_FALSE(config.IsValid(&why));
  EXPECT_NE(why.find("overlap_dist_m"), std::string::npos) << why;
  EXPECT_THROW(Match3dMatcher(config.match3d), std::invalid_argument);
}

}  // namespace
}  // namespace regolith::slam
