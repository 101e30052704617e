// The rover in the world (issue 33, item 4): the body mesh is closed, outward and sized as
// configured, stands on the path's footprint, and its shadow lands on the ground where the sun
// direction puts it, moves and turns with the rover, and is absent when the option is off.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "render_test_util.h"
#include "sim/render/renderer.h"
#include "sim/render/rover_body.h"

namespace regolith::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kBodyHeight = 0.3;  // the path's default: body origin above the ground [m]

std::array<Eigen::Vector3d, 4> Footprint() {
  const double f = 0.3, l = 0.3, h = -kBodyHeight;  // wheelbase and track 0.6 m
  return {Eigen::Vector3d(f, l, h), Eigen::Vector3d(f, -l, h), Eigen::Vector3d(-f, l, h), Eigen::Vector3d(-f, -l, h)};
}

RoverMount Mount(const StereoRigConfig& rig) {
  const RigGeometry g = rig.Geometry();
  return RoverMount{Footprint(), g.T_body_left.translation(), g.T_body_right.translation()};
}

/// Signed volume by the divergence theorem: positive for a closed mesh with outward faces.
double SignedVolume(const terrain::Mesh& m) {
  double v = 0.0;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(),
                          c = m.vertices[t[2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

TEST(RoverBody, MeshIsClosedAndEveryFaceLooksOutward) {
  const terrain::Mesh m = BuildRoverMesh(RoverBodyConfig{}, Mount(StereoRigConfig{}));
  ASSERT_FALSE(m.triangles.empty());
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice in one direction";
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "edge " << edge.first << "-" << edge.second << " is open";
  }
  EXPECT_GT(SignedVolume(m), 0.0) << "faces point inward";
}

TEST(RoverBody, PartsHaveTheConfiguredSizes) {
  RoverBodyConfig c;
  const StereoRigConfig rig;
  const terrain::Mesh m = BuildRoverMesh(c, Mount(rig));
  // Chassis + 4 wheels (24-gon prisms) + 4 struts + head + mast, each a closed part.
  const double wheel = 0.5 * 24 * std::sin(2 * M_PI / 24) * c.wheel_radius_m * c.wheel_radius_m * c.wheel_width_m;
  const double chassis = c.chassis_length_m * c.chassis_width_m * c.chassis_height_m;
  const double s = 0.5 * c.wheel_radius_m, strut_y = (0.3 - 0.5 * c.wheel_width_m) - 0.5 * c.chassis_width_m;
  const double hub_z = -kBodyHeight + c.wheel_radius_m;
  const double strut = s * strut_y * (0.0 - (hub_z - 0.5 * s));  // from below the hub up to z = 0
  const double head = c.head_size_m * c.head_size_m * (rig.baseline_m + c.head_size_m);
  const double mast = c.mast_width_m * c.mast_width_m * ((rig.mast_m - 0.5 * c.head_size_m) - 0.5 * c.chassis_height_m);
  EXPECT_NEAR(SignedVolume(m), chassis + 4 * wheel + 4 * strut + head + mast, 1e-6);
  // The wheels touch the ground at the footprint's contacts, no lower.
  float lowest = 1e9f;
  for (const Eigen::Vector3f& v : m.vertices) lowest = std::min(lowest, v.z());
  EXPECT_NEAR(lowest, -kBodyHeight, 1e-6);
  float top = -1e9f;
  for (const Eigen::Vector3f& v : m.vertices) top = std::max(top, v.z());
  EXPECT_NEAR(top, rig.mast_m + 0.5 * c.head_size_m, 1e-6) << "the head sits around the cameras";
}

TEST(RoverBody, BoundingSphereHoldsEveryVertexAndRaysMissItWhenTheyShould) {
  const terrain::Mesh m = BuildRoverMesh(RoverBodyConfig{}, Mount(StereoRigConfig{}));
  const BoundingSphere s = BoundingSphereOf(m);
  for (const Eigen::Vector3f& v : m.vertices) EXPECT_LE((v - s.centre).norm(), s.radius);
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  EXPECT_TRUE(RayMeetsSphere(s.centre - 5.0f * up, up, s));
  EXPECT_FALSE(RayMeetsSphere(s.centre - 5.0f * up, -up, s)) << "the sphere lies behind the ray";
  EXPECT_FALSE(RayMeetsSphere(s.centre + Eigen::Vector3f(s.radius + 0.01f, 0, -5), up, s));
}

TEST(RoverBody, RejectsAWheelWiderThanTheChassisIsLong) {
  RoverBodyConfig c;
  c.wheel_width_m = 0.8;
  std::string why;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("wheel_width_m: 0.8"), std::string::npos) << why;
  c = RoverBodyConfig{};
  c.mast_width_m = -1.0;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("mast_width_m"), std::string::npos) << why;
}

/// The rover standing on flat ground z = 0 at (x, y) with heading yaw (counter-clockwise from east).
Eigen::Isometry3d BodyAt(double x, double y, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, kBodyHeight);
  return T;
}

struct ShadowScene {
  terrain::Terrain terrain = testing::MakeTerrain(16.0, 0.05, [](double, double) { return 0.0; }, 0.3, 0.0);
  StereoRigConfig rig = testing::SmallRig();
};

/// Radiance at the left camera's image of world point p, the body at T_world_body.
float RadianceAt(const StereoRenderer& r, const Eigen::Isometry3d& T_world_body, const Lighting& sun,
                 const Eigen::Vector3d& p_world) {
  const Eigen::Isometry3d T_world_cam = T_world_body * r.geometry().T_body_left;
  const RenderedView v = r.TraceRadiance(T_world_cam, sun, 0);
  const Eigen::Vector2d uv = r.geometry().left.Project(T_world_cam.inverse() * p_world);
  const int u = static_cast<int>(std::lround(uv.x())), w = static_cast<int>(std::lround(uv.y()));
  EXPECT_TRUE(u >= 0 && u < v.image.cols && w >= 0 && w < v.image.rows) << "point " << p_world.transpose() << " off the image";
  if (!(u >= 0 && u < v.image.cols && w >= 0 && w < v.image.rows)) return -1.0f;
  return v.image.at<float>(w, u);
}

/// Where the sun puts the shadow of body point q_body on the ground z = 0.
Eigen::Vector3d ShadowOnGround(const Eigen::Isometry3d& T_world_body, const Eigen::Vector3d& q_body, const Lighting& sun) {
  const Eigen::Vector3d q = T_world_body * q_body, l = sun.SunDirectionWorld();
  return q - (q.z() / l.z()) * l;
}

class RoverShadowModes : public ::testing::TestWithParam<ShadowMode> {};

TEST_P(RoverShadowModes, FallsWhereTheSunPutsItAndTurnsWithTheRover) {
  ShadowScene s;
  RenderConfig config = testing::LinearConfig();
  config.shadows = GetParam();
  config.rover.shadow = true;
  const StereoRenderer with(s.terrain, s.rig, config, s.rig.Geometry(), Footprint());
  RenderConfig no_rover = config;
  no_rover.rover.shadow = false;
  const StereoRenderer without(s.terrain, s.rig, no_rover);
  const Eigen::Vector3d head_body = 0.5 * (with.geometry().T_body_left.translation() + with.geometry().T_body_right.translation());
  const Eigen::Vector3d mast_body(head_body.x(), head_body.y(), 0.7 * head_body.z());
  // Heading east with the sun behind (west, azimuth 270), then heading north with the sun south
  // (azimuth 180): the same shadow in the body frame, so a wrong rotation moves it off.
  for (const auto& [yaw_deg, azimuth_deg] : {std::pair{0.0, 270.0}, std::pair{90.0, 180.0}, std::pair{90.0, 195.0}}) {
    const Lighting sun = testing::Sun(azimuth_deg, 30.0, 0.0);
    const Eigen::Isometry3d T_world_body = BodyAt(0.7, -0.4, yaw_deg * kDeg);
    SCOPED_TRACE("yaw " + std::to_string(yaw_deg) + " sun azimuth " + std::to_string(azimuth_deg));
    for (const Eigen::Vector3d& q_body : {head_body, mast_body}) {
      const Eigen::Vector3d p = ShadowOnGround(T_world_body, q_body, sun);
      EXPECT_GT(RadianceAt(without, T_world_body, sun, p), 0.01f) << "lit without the rover";
      EXPECT_EQ(RadianceAt(with, T_world_body, sun, p), 0.0f) << "the body's shadow (no sky light)";
      // 0.3 m aside (across the shadow) the ground is lit: the head is 0.17 m wide.
      const Eigen::Vector3d l = sun.SunDirectionWorld();
      const Eigen::Vector3d across = Eigen::Vector3d(-l.y(), l.x(), 0.0).normalized();
      EXPECT_FLOAT_EQ(RadianceAt(with, T_world_body, sun, p + 0.3 * across),
                      RadianceAt(without, T_world_body, sun, p + 0.3 * across)) << "beside the shadow";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SunMapAndRays, RoverShadowModes, ::testing::Values(ShadowMode::kSunMap, ShadowMode::kRays));

TEST(RoverShadow, MovesWithTheRover) {
  ShadowScene s;
  RenderConfig config = testing::LinearConfig();
  config.rover.shadow = true;
  const StereoRenderer r(s.terrain, s.rig, config, s.rig.Geometry(), Footprint());
  const Lighting sun = testing::Sun(270.0, 30.0, 0.0);
  const Eigen::Vector3d head_body(0.0, 0.0, s.rig.mast_m);
  const Eigen::Isometry3d here = BodyAt(0.0, 0.0, 0.0), there = BodyAt(0.0, 1.0, 0.0);
  const Eigen::Vector3d p = ShadowOnGround(here, head_body, sun);
  EXPECT_EQ(RadianceAt(r, here, sun, p), 0.0f);
  EXPECT_EQ(RadianceAt(r, there, sun, p + Eigen::Vector3d(0, 1, 0)), 0.0f) << "1 m north, the shadow with it";
  EXPECT_GT(RadianceAt(r, there, sun, p), 0.01f) << "where the shadow was, the ground is lit once the rover moved";
}

TEST(RoverShadow, OffRendersTheSameImageBitForBitAndOnNeedsTheFootprint) {
  ShadowScene s;
  const RenderConfig config = testing::LinearConfig();
  const StereoRenderer plain(s.terrain, s.rig, config);
  const StereoRenderer with_footprint(s.terrain, s.rig, config, s.rig.Geometry(), Footprint());
  const Lighting sun = testing::Sun(270.0, 30.0, 0.2);
  const StereoPair a = plain.Render(BodyAt(0, 0, 0), sun, 3), b = with_footprint.Render(BodyAt(0, 0, 0), sun, 3);
  EXPECT_EQ(cv::norm(a.left.image, b.left.image, cv::NORM_INF), 0.0);
  RenderConfig on = config;
  on.rover.shadow = true;
  EXPECT_THROW(StereoRenderer(s.terrain, s.rig, on), std::invalid_argument);
  // A sun in front of the rover puts the shadow behind it, out of view: the image is unchanged.
  const StereoRenderer shadowed(s.terrain, s.rig, on, s.rig.Geometry(), Footprint());
  const Lighting ahead = testing::Sun(90.0, 30.0, 0.2);
  const StereoPair c = plain.Render(BodyAt(0, 0, 0), ahead, 3), d = shadowed.Render(BodyAt(0, 0, 0), ahead, 3);
  EXPECT_EQ(cv::norm(c.left.image, d.left.image, cv::NORM_INF), 0.0) << "the shadow lies behind the cameras";
  const StereoPair e = shadowed.Render(BodyAt(0, 0, 0), sun, 3);
  EXPECT_GT(cv::norm(a.left.image, e.left.image, cv::NORM_L1), 0.0) << "the sun behind: the shadow is in view";
}

}  // namespace
}  // namespace regolith::sim
