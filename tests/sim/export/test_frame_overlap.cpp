// frame_overlap on synthetic depth: identical views -> 1, views facing away -> 0, half-shifted
// view -> about one half, an occluder in front of the surface -> 0, pairs < 30 s apart skipped.
#include <gtest/gtest.h>

#include "sim/export/frame_overlap.h"

namespace regolith::sim {
namespace {

constexpr int64_t kSecond = 1000000000LL;

PinholeCamera Camera() {
  PinholeCamera c;
  c.width = 160;
  c.height = 120;
  c.fx = c.fy = 100.0;
  c.cx = 79.5;
  c.cy = 59.5;
  return c;
}

/// z-depth of a camera at T_world_cam looking at the wall plane z_world = wall_z (facing it).
cv::Mat WallDepth(const PinholeCamera& c, const Eigen::Isometry3d& T_world_cam, double wall_z) {
  cv::Mat depth(c.height, c.width, CV_32FC1, cv::Scalar(0));
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3d ray_cam((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
      const Eigen::Vector3d ray_world = T_world_cam.linear() * ray_cam;
      const double s = (wall_z - T_world_cam.translation().z()) / ray_world.z();
      if (s > 0) depth.at<float>(v, u) = static_cast<float>(s);  // z-depth = s (ray_cam.z = 1)
    }
  }
  return depth;
}

TEST(FrameOverlap, IdenticalDisjointShiftedAndOccludedViews) {
  const PinholeCamera cam = Camera();
  FrameOverlap overlap(cam);
  const Eigen::Isometry3d T_a = Eigen::Isometry3d::Identity();  // looks along +z at the wall z = 5
  const Eigen::Isometry3d T_away = Eigen::Isometry3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()));
  // Shift by half the wall footprint: the image covers 160/100 * 5 = 8 m of wall in x.
  const Eigen::Isometry3d T_half = Eigen::Isometry3d(Eigen::Translation3d(4.0, 0, 0));
  overlap.AddFrame(0, T_a, WallDepth(cam, T_a, 5.0));                  // 0
  overlap.AddFrame(40 * kSecond, T_a, WallDepth(cam, T_a, 5.0));       // 1: same view, 40 s later
  overlap.AddFrame(80 * kSecond, T_away, WallDepth(cam, T_away, -5.0));  // 2: faces away
  overlap.AddFrame(120 * kSecond, T_half, WallDepth(cam, T_half, 5.0));  // 3: half shifted
  cv::Mat occluded = WallDepth(cam, T_a, 5.0);
  occluded.setTo(2.0f);  // something 2 m in front hides the wall
  overlap.AddFrame(160 * kSecond, T_a, occluded);                      // 4
  overlap.AddFrame(170 * kSecond, T_a, WallDepth(cam, T_a, 5.0));      // 5: only 10 s after 4

  EXPECT_NEAR(overlap.Overlap(0, 1), 1.0, 1e-9) << "identical views";
  EXPECT_EQ(overlap.Overlap(0, 2), 0.0) << "facing away";
  EXPECT_NEAR(overlap.Overlap(0, 3), 0.5, 0.05) << "half shifted";
  EXPECT_EQ(overlap.Overlap(0, 4), 0.0) << "occluded by something in front";

  const std::vector<FrameOverlapPair> pairs = overlap.ComputePairs();
  auto find = [&](int i, int j) -> const FrameOverlapPair* {
    for (const auto& p : pairs) if (p.i == i && p.j == j) return &p;
    return nullptr;
  };
  ASSERT_NE(find(0, 1), nullptr);
  ASSERT_NE(find(1, 0), nullptr) << "ordered pairs, both directions";
  EXPECT_EQ(find(0, 1)->t_j_ns, 40 * kSecond);
  EXPECT_EQ(find(0, 2), nullptr);
  EXPECT_EQ(find(0, 4), nullptr);
  ASSERT_NE(find(0, 3), nullptr);
  EXPECT_NEAR(find(0, 3)->overlap, 0.5, 0.05);
  EXPECT_EQ(find(4, 5), nullptr) << "less than 30 s apart";
  EXPECT_NE(find(0, 5), nullptr);
}

TEST(FrameOverlap, RejectsBadInput) {
  EXPECT_THROW(FrameOverlap(Camera(), FrameOverlapConfig{30.0, 2.0}), std::invalid_argument);
  FrameOverlap overlap(Camera());
  EXPECT_THROW(overlap.AddFrame(0, Eigen::Isometry3d::Identity(), cv::Mat(10, 10, CV_32FC1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace regolith::sim
