// Terrain following: the wheels stay on the ground, roll/pitch follow a tilted plane exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/motion/terrain_follow.h"
#include "tests/sim/motion/motion_test_util.h"

namespace regolith::sim {
namespace {

constexpr int64_t kMs = 1000000;

// Largest |wheel contact z − ground z| along the trajectory [m]; *beyond_twist = the largest
// part of it not explained by the ground's twist (a rigid body on four points cannot touch a
// twisted surface with all of them: the best plane misses each by |z_fl − z_fr − z_rl + z_rr|/4).
double MaxWheelError(const Trajectory& trajectory, const terrain::Heightfield& ground,
                     double* beyond_twist = nullptr) {
  const auto wheels = motion::WheelContactsBody(trajectory.config());
  double worst = 0.0, worst_beyond = 0.0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 20 * kMs) {
    const Eigen::Isometry3d T = trajectory.At(t).T_world_body;
    double error[4], z[4];
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = T * wheels[k];
      z[k] = ground.HeightAt(p.x(), p.y());
      error[k] = std::abs(p.z() - z[k]);
      worst = std::max(worst, error[k]);
    }
    const double twist = std::abs(z[0] - z[1] - z[2] + z[3]) / 4.0;
    for (double e : error) worst_beyond = std::max(worst_beyond, e - twist);
  }
  if (beyond_twist) *beyond_twist = worst_beyond;
  return worst;
}

TEST(TerrainFollow, WheelsStayOnUndulatingGround) {
  const terrain::Heightfield ground = motion_test::MakeGround(motion_test::Undulating);
  const Trajectory trajectory(motion_test::Smooth(motion_test::RealisticPath()), ground);
  double beyond_twist = 0.0;
  const double worst = MaxWheelError(trajectory, ground, &beyond_twist);
  std::cout << "[ measured ] max wheel contact height error on undulating ground: " << worst
            << " m, of which beyond the ground's twist (smoothing): " << beyond_twist << " m\n";
  EXPECT_LT(worst, 0.01) << "wheel contact height error";
  EXPECT_LT(beyond_twist, 0.002) << "the spline smoothing adds little to the rigid-footprint misfit";
}

TEST(TerrainFollow, RollAndPitchFollowATiltedPlane) {
  const double gx = 0.12, gy = -0.07;  // slopes of z = gx·x + gy·y
  const terrain::Heightfield ground = motion_test::MakeGround([&](double x, double y) { return gx * x + gy * y; });
  const Eigen::Vector3d normal = Eigen::Vector3d(-gx, -gy, 1.0).normalized();
  PathConfig config = motion_test::RealisticPath();
  PathSegment turn;
  turn.kind = PathSegment::Kind::kTurnInPlace;
  turn.angle_rad = 2.0;
  config.segments.push_back(turn);
  const Trajectory trajectory(motion_test::Smooth(config), ground);
  double worst_line = 0.0, worst_all = 0.0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 20 * kMs) {
    const BodyState s = trajectory.At(t);
    const double angle = std::acos(std::min(1.0, s.T_world_body.linear().col(2).dot(normal)));
    worst_all = std::max(worst_all, angle);
    if (std::abs(s.omega_body.z()) < 1e-12) worst_line = std::max(worst_line, angle);
  }
  const double wheels = MaxWheelError(trajectory, ground);
  std::cout << "[ measured ] body z vs plane normal: " << worst_line << " rad on lines and stops, "
            << worst_all << " rad anywhere (arcs, turns in place); wheel height error " << wheels << " m\n";
  // Exact up to the float heights of the grid: the contact plane's world gradient is constant on
  // a plane, whatever the yaw does.
  EXPECT_LT(worst_all, 1e-6) << "roll/pitch follow the plane on lines, arcs and turns in place";
  EXPECT_LT(wheels, 1e-6) << "all four wheels on the tilted plane";
}

TEST(TerrainFollow, RestingPoseOnAPlaneIsExact) {
  const double gx = 0.2, gy = 0.1;
  const terrain::Heightfield ground = motion_test::MakeGround([&](double x, double y) { return gx * x + gy * y; });
  const PathConfig config;
  for (double yaw = -3.0; yaw < 3.2; yaw += 0.5) {
    const motion::Vector6d q = motion::RestingPose(ground, config, {1.0, 2.0}, yaw, "test");
    const Eigen::Matrix3d R = motion::RotationZYX(q[motion::kYaw], q[motion::kPitch], q[motion::kRoll]);
    const Eigen::Vector3d n = Eigen::Vector3d(-gx, -gy, 1.0).normalized();
    EXPECT_LT((R.col(2) - n).norm(), 1e-6) << "yaw " << yaw;
    EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), yaw, 1e-12) << "yaw is kept";
    EXPECT_LT((q.head<3>() - Eigen::Vector3d(1.0, 2.0, gx + 2 * gy)).norm(), 1e-6)
        << "footprint centre on the plane, yaw " << yaw;
    const BodyState body = motion::BodyFromChannels(q, motion::Vector6d::Zero(), motion::Vector6d::Zero(),
                                                    config.body_height_m);
    EXPECT_LT((body.T_world_body.translation() - q.head<3>() - config.body_height_m * n).norm(), 1e-6)
        << "body origin body_height_m above the centre along the normal, yaw " << yaw;
  }
}

}  // namespace
}  // namespace regolith::sim
