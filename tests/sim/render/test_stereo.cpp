// Stereo geometry is exact: the GT disparity f·b/z maps a left pixel to the right pixel that
// sees the same surface point (checked with the right camera's own depth).
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_util.h"
#include "sim/render/renderer.h"

namespace regolith::sim {
namespace {

float Bilinear(const cv::Mat& img, double u, double v) {
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  const float fu = static_cast<float>(u - u0), fv = static_cast<float>(v - v0);
  const float a = img.at<float>(v0, u0), b = img.at<float>(v0, u0 + 1);
  const float c = img.at<float>(v0 + 1, u0), d = img.at<float>(v0 + 1, u0 + 1);
  return (1 - fv) * ((1 - fu) * a + fu * b) + fv * ((1 - fu) * c + fu * d);
}

TEST(Stereo, RigIsRectifiedWithBaselineAlongX) {
  const StereoRigConfig rig;
  const Eigen::Isometry3d T = rig.T_right_left();
  EXPECT_TRUE(T.linear().isIdentity(1e-12)) << "rectified: identical orientation";
  EXPECT_NEAR(T.translation().x(), -rig.baseline_m, 1e-12);
  // A point at depth z projects with disparity f·b/z and the same row.
  const PinholeCamera cam = rig.Camera();
  const Eigen::Vector3d p_left(0.3, -0.2, 2.5);
  const Eigen::Vector2d l = cam.Project(p_left), r = cam.Project(T * p_left);
  EXPECT_NEAR(l.x() - r.x(), rig.fx * rig.baseline_m / p_left.z(), 1e-9);
  EXPECT_NEAR(l.y(), r.y(), 1e-12);
  // The optical axis points forward and down by the tilt, the image x axis to the body's right.
  const Eigen::Isometry3d Tb = rig.T_body_left();
  EXPECT_NEAR(std::asin(-Tb.linear().col(2).z()), rig.tilt_rad, 1e-12);
  EXPECT_NEAR(Tb.linear().col(0).y(), -1.0, 1e-12);
}

TEST(Stereo, GroundTruthDisparityMapsLeftToRightPixel) {
  // Smooth bumps so depth varies over the image but has no occlusions.
  const terrain::Terrain t = testing::MakeTerrain(16.0, 0.05, [](double x, double y) {
    return 0.15 * std::sin(1.3 * x) * std::cos(0.9 * y) + 0.05 * std::sin(3.1 * y + 0.4);
  });
  const StereoRigConfig rig = testing::SmallRig();
  const StereoRenderer renderer(t, rig, testing::LinearConfig());
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  T_world_body.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const StereoPair pair = renderer.Render(T_world_body, testing::Sun(200, 35), 3);
  // The pair's poses follow the rig.
  const Eigen::Isometry3d T_right_left = pair.T_world_right.inverse() * pair.T_world_left;
  EXPECT_TRUE(T_right_left.isApprox(rig.T_right_left(), 1e-12));
  int checked = 0, good = 0;
  for (int v = 1; v < rig.height - 1; ++v) {
    for (int u = 1; u < rig.width - 1; ++u) {
      const float z = pair.left.depth.at<float>(v, u);
      if (z <= 0.0f) continue;
      const double ur = u - rig.fx * rig.baseline_m / z;
      if (ur < 1.0 || ur > rig.width - 2) continue;
      const float zr = Bilinear(pair.right.depth, ur, v);
      ++checked;
      // Bilinear interpolation of depth between right pixels: exact up to the surface curvature.
      if (std::abs(zr - z) < 2e-3 * z) ++good;
    }
  }
  ASSERT_GT(checked, rig.width * rig.height / 2);
  EXPECT_GE(good, 0.995 * checked) << good << " of " << checked << " pixels agree";
}

}  // namespace
}  // namespace regolith::sim
