// frame_overlap on synthetic depth: identical views -> 1, views facing away -> 0, half-shifted
// view -> about one half, an occluder in front of the surface -> 0, pairs < 30 s apart skipped;
// only surface within the near range counts; rows carry camera distance and heading difference.
#include <gtest/gtest.h>

#include <cmath>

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
  const Eigen::Isometry3d T_a = Eigen::Isometry3d::Identity();  // looks along +z at the wall z = 2.5
  const Eigen::Isometry3d T_away = Eigen::Isometry3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()));
  // Shift by half the wall footprint: the image covers 160/100 * 2.5 = 4 m of wall in x (all of
  // it within the 4 m near range: the corners are 3.5 m away).
  const Eigen::Isometry3d T_half = Eigen::Isometry3d(Eigen::Translation3d(2.0, 0, 0));
  overlap.AddFrame(0, T_a, WallDepth(cam, T_a, 2.5));                  // 0
  overlap.AddFrame(40 * kSecond, T_a, WallDepth(cam, T_a, 2.5));       // 1: same view, 40 s later
  overlap.AddFrame(80 * kSecond, T_away, WallDepth(cam, T_away, -2.5));  // 2: faces away
  overlap.AddFrame(120 * kSecond, T_half, WallDepth(cam, T_half, 2.5));  // 3: half shifted
  cv::Mat occluded = WallDepth(cam, T_a, 2.5);
  occluded.setTo(1.0f);  // something 1 m in front hides the wall
  overlap.AddFrame(160 * kSecond, T_a, occluded);                      // 4
  overlap.AddFrame(170 * kSecond, T_a, WallDepth(cam, T_a, 2.5));      // 5: only 10 s after 4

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

/// A camera at (x, y, 1.5 m) looking 45° down at the ground plane z = 0, heading yaw (from +x).
Eigen::Isometry3d GroundCamera(double x, double y, double yaw) {
  // Camera axes in the world: z (forward) = heading tilted down, x (right), y (down).
  const Eigen::Vector3d fwd(std::cos(yaw) * std::sqrt(0.5), std::sin(yaw) * std::sqrt(0.5), -std::sqrt(0.5));
  const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << right, fwd.cross(right), fwd;
  T.translation() = Eigen::Vector3d(x, y, 1.5);
  return T;
}

/// z-depth of the ground plane z = 0 seen from T_world_cam (0 where the ray misses it).
cv::Mat GroundDepth(const PinholeCamera& c, const Eigen::Isometry3d& T_world_cam) {
  cv::Mat depth(c.height, c.width, CV_32FC1, cv::Scalar(0));
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3d ray_world = T_world_cam.linear() * Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
      const double s = -T_world_cam.translation().z() / ray_world.z();
      if (s > 0) depth.at<float>(v, u) = static_cast<float>(s);
    }
  return depth;
}

TEST(FrameOverlap, OnlyNearSurfaceCountsAndRowsCarryViewpointChange) {
  const PinholeCamera cam = Camera();
  FrameOverlap overlap(cam);
  const Eigen::Isometry3d T0 = GroundCamera(0, 0, 0), T1 = GroundCamera(0, 0, 30 * M_PI / 180);
  const Eigen::Isometry3d T2 = GroundCamera(1.0, 0, 0), T3 = GroundCamera(20.0, 0, 0);
  overlap.AddFrame(0, T0, GroundDepth(cam, T0));
  overlap.AddFrame(40 * kSecond, T1, GroundDepth(cam, T1));   // turned 30° on the spot
  overlap.AddFrame(80 * kSecond, T2, GroundDepth(cam, T2));   // 1 m ahead
  overlap.AddFrame(120 * kSecond, T3, GroundDepth(cam, T3));  // 20 m ahead: the far field only
  const std::vector<FrameOverlapPair> pairs = overlap.ComputePairs();
  auto find = [&](int i, int j) -> const FrameOverlapPair* {
    for (const auto& p : pairs) if (p.i == i && p.j == j) return &p;
    return nullptr;
  };
  ASSERT_NE(find(0, 1), nullptr);
  EXPECT_NEAR(find(0, 1)->heading_difference_rad, 30 * M_PI / 180, 1e-9);
  EXPECT_NEAR(find(0, 1)->camera_distance_m, 0.0, 1e-9);
  ASSERT_NE(find(0, 2), nullptr);
  EXPECT_NEAR(find(0, 2)->camera_distance_m, 1.0, 1e-9);
  EXPECT_NEAR(find(0, 2)->heading_difference_rad, 0.0, 1e-9);
  EXPECT_EQ(find(0, 3), nullptr) << "20 m apart: no near surface in common";
  EXPECT_EQ(find(3, 0), nullptr);
  for (const auto& p : pairs) EXPECT_LE(p.camera_distance_m, 2 * 4.0) << p.i << "," << p.j;
  // Camera 4 stands 5 m behind camera 0 and sees the ground up to 1.2 m ahead of it, but only
  // beyond its own 4 m near range: no pair at 4 m, a pair when the range is widened to 40 m.
  const Eigen::Isometry3d T4 = GroundCamera(-5.0, 0, 0);
  overlap.AddFrame(160 * kSecond, T4, GroundDepth(cam, T4));
  FrameOverlapConfig far;
  far.near_range_m = 40.0;
  FrameOverlap wide(cam, far);
  wide.AddFrame(0, T0, GroundDepth(cam, T0));
  wide.AddFrame(160 * kSecond, T4, GroundDepth(cam, T4));
  EXPECT_EQ(overlap.Overlap(0, 4), 0.0) << "near range 4 m";
  EXPECT_GT(wide.Overlap(0, 1), 0.05) << "a 40 m range counts the shared far field";
}

TEST(FrameOverlap, RejectsBadInput) {
  EXPECT_THROW(FrameOverlap(Camera(), FrameOverlapConfig{30.0, 2.0}), std::invalid_argument);
  FrameOverlapConfig no_range;
  no_range.near_range_m = 0.0;
  EXPECT_THROW(FrameOverlap(Camera(), no_range), std::invalid_argument);
  FrameOverlap overlap(Camera());
  EXPECT_THROW(overlap.AddFrame(0, Eigen::Isometry3d::Identity(), cv::Mat(10, 10, CV_32FC1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace regolith::sim
