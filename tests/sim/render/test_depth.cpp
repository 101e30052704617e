// Ground-truth depth is exact on analytic surfaces (issue 2: 1e-4 relative per pixel).
#include <gtest/gtest.h>

#include "render_test_util.h"
#include "sim/render/renderer.h"

namespace regolith::sim {
namespace {

using testing::MakeTerrain;

struct PlaneCase {
  const char* name;
  double a, b, c;  // z = a x + b y + c (planar, so every grid triangle lies exactly on it)
  double k1;       // lens distortion
};

class DepthOnPlane : public ::testing::TestWithParam<PlaneCase> {};

TEST_P(DepthOnPlane, MatchesAnalyticZDepthPerPixel) {
  const PlaneCase pc = GetParam();
  const terrain::Terrain t = MakeTerrain(20.0, 0.1, [&](double x, double y) { return pc.a * x + pc.b * y + pc.c; });
  StereoRigConfig rig = testing::SmallRig();
  rig.k1 = pc.k1;
  const StereoRenderer renderer(t, rig, testing::LinearConfig());
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  T_world_body.translation() = Eigen::Vector3d(0.3, -0.2, 0.5);
  T_world_body.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const StereoPair pair = renderer.Render(T_world_body, testing::Sun(135, 40), 0);
  const PinholeCamera cam = rig.Camera();
  const Eigen::Matrix3d R = pair.T_world_left.linear();
  const Eigen::Vector3d o = pair.T_world_left.translation();
  const Eigen::Vector3d n(-pc.a, -pc.b, 1.0);  // plane n·p = c
  int hits = 0;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector2d xy = cam.Undistort(Eigen::Vector2d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy));
      const Eigen::Vector3d d = R * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
      const double z = (pc.c - n.dot(o)) / n.dot(d);  // ray parameter = z-depth since d_cam.z = 1
      const Eigen::Vector3d p = o + z * d;
      const bool on_terrain = z > 0 && std::abs(p.x()) < 9.9 && std::abs(p.y()) < 9.9;
      const float depth = pair.left.depth.at<float>(v, u);
      if (!on_terrain) continue;
      ++hits;
      ASSERT_NEAR(depth, z, 1e-4 * z) << pc.name << " pixel (" << u << ", " << v << ")";
      ASSERT_EQ(pair.left.semantic.at<uint8_t>(v, u), static_cast<uint8_t>(terrain::SurfaceId::kGround))
          << pc.name << " pixel (" << u << ", " << v << ")";
    }
  }
  EXPECT_GT(hits, cam.width * cam.height / 2) << pc.name << ": the plane should fill most of the image";
}

INSTANTIATE_TEST_SUITE_P(Planes, DepthOnPlane,
                         ::testing::Values(PlaneCase{"flat", 0.0, 0.0, 0.0, 0.0},
                                           PlaneCase{"inclined", 0.1, -0.15, 0.2, 0.0},
                                           PlaneCase{"flat_distorted", 0.0, 0.0, -0.1, -0.12}),
                         [](const ::testing::TestParamInfo<PlaneCase>& info) { return info.param.name; });

TEST(Depth, SkyPixelsHaveZeroDepthAndSemantic) {
  const terrain::Terrain t = MakeTerrain(4.0, 0.1, [](double, double) { return 0.0; });
  const StereoRigConfig rig = testing::SmallRig();
  const StereoRenderer renderer(t, rig, testing::LinearConfig());
  // Level body: the top image rows look above the horizon (tilt 20° < half vertical FOV 23°).
  const StereoPair pair = renderer.Render(Eigen::Isometry3d::Identity(), testing::Sun(0, 30), 0);
  EXPECT_EQ(pair.left.depth.at<float>(0, 80), 0.0f) << "top row looks at the sky";
  EXPECT_EQ(pair.left.semantic.at<uint8_t>(0, 80), 0) << "top row looks at the sky";
  EXPECT_GT(pair.left.depth.at<float>(119, 80), 0.0f) << "bottom row sees the ground";
}

}  // namespace
}  // namespace regolith::sim
