// Trajectory: C2 continuity in time, rest-to-rest motion, real stops, cruise speed, and the
// geometry of each primitive (on flat ground, where the footprint centre is the body's x/y).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "tests/sim/motion/motion_test_util.h"

namespace regolith::sim {
namespace {

using Kind = PathSegment::Kind;
constexpr int64_t kMs = 1000000;

PathSegment Segment(Kind kind) {
  PathSegment seg;
  seg.kind = kind;
  return seg;
}

terrain::Heightfield Flat() { return motion_test::MakeGround([](double, double) { return 0.0; }); }

Eigen::Vector3d LogSO3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

double Yaw(const BodyState& s) {
  const Eigen::Vector3d x = s.T_world_body.linear().col(0);
  return std::atan2(x.y(), x.x());
}

/// Central differences over ±h of position, velocity, attitude and ω against the analytic values.
void ExpectDerivativesMatch(const Trajectory& trajectory, int64_t h, const char* what) {
  double worst_v = 0.0, worst_a = 0.0, worst_w = 0.0, worst_alpha = 0.0;
  const double dt = 2e-9 * h;
  for (int64_t t = 2 * h; t < trajectory.duration_ns() - 2 * h; t += 37 * kMs) {
    const BodyState m = trajectory.At(t - h), c = trajectory.At(t), p = trajectory.At(t + h);
    const Eigen::Vector3d v_fd = (p.T_world_body.translation() - m.T_world_body.translation()) / dt;
    const Eigen::Vector3d a_fd = (p.v_world - m.v_world) / dt;
    const Eigen::Vector3d w_fd = LogSO3(m.T_world_body.linear().transpose() * p.T_world_body.linear()) / dt;
    worst_v = std::max(worst_v, (v_fd - c.v_world).norm());
    worst_a = std::max(worst_a, (a_fd - c.a_world).norm());
    worst_w = std::max(worst_w, (w_fd - c.omega_body).norm());
    worst_alpha = std::max(worst_alpha, ((p.omega_body - m.omega_body) / dt - c.alpha_body).norm());
  }
  std::cout << "[ measured ] " << what << ", h " << h << " ns: max |FD - analytic|: v " << worst_v << " m/s, a "
            << worst_a << " m/s², ω " << worst_w << " rad/s, ω̇ " << worst_alpha << " rad/s²\n";
  EXPECT_LT(worst_v, 1e-6) << what << ": velocity is the derivative of position";
  EXPECT_LT(worst_a, 1e-5) << what << ": acceleration is the derivative of velocity";
  EXPECT_LT(worst_w, 1e-5) << what << ": ω_body is the derivative of the attitude";
  EXPECT_LT(worst_alpha, 1e-4) << what << ": alpha_body is the derivative of ω_body";
}

TEST(Trajectory, FiniteDifferencesMatchAnalyticDerivatives) {
  const terrain::Heightfield ground = motion_test::MakeGround(motion_test::Undulating);
  ExpectDerivativesMatch(Trajectory(motion_test::Smooth(motion_test::RealisticPath()), ground), kMs, "smooth path");
  // Ride vibration reaches 10 Hz: ±50 us keeps the differences' truncation error below the bounds.
  ExpectDerivativesMatch(Trajectory(motion_test::RealisticPath(), ground), kMs / 20, "with ride vibration");
}

// Largest change of a and ω between samples `step` apart over the whole trajectory.
std::pair<double, double> MaxChange(const Trajectory& trajectory, int64_t step) {
  BodyState previous = trajectory.At(0);
  double max_da = 0.0, max_dw = 0.0;
  for (int64_t t = step; t <= trajectory.duration_ns(); t += step) {
    const BodyState s = trajectory.At(t);
    max_da = std::max(max_da, (s.a_world - previous.a_world).norm());
    max_dw = std::max(max_dw, (s.omega_body - previous.omega_body).norm());
    previous = s;
  }
  return {max_da, max_dw};
}

TEST(Trajectory, AccelerationAndAngularVelocityHaveNoJumps) {
  // C2: a and ω are continuous, so their largest change between samples shrinks with the step
  // (by 4 from 1 ms to 0.25 ms); a jump anywhere would keep it constant.
  const terrain::Heightfield ground = motion_test::MakeGround(motion_test::Undulating);
  const Trajectory trajectory(motion_test::Smooth(motion_test::RealisticPath()), ground);
  const auto [da_coarse, dw_coarse] = MaxChange(trajectory, kMs);
  const auto [da_fine, dw_fine] = MaxChange(trajectory, kMs / 4);
  std::cout << "[ measured ] max change per 1 ms / 0.25 ms: a " << da_coarse << " / " << da_fine
            << " m/s², ω " << dw_coarse << " / " << dw_fine << " rad/s\n";
  EXPECT_GT(da_coarse / da_fine, 3.5) << "acceleration is continuous";
  EXPECT_GT(dw_coarse / dw_fine, 3.5) << "angular velocity is continuous";
  EXPECT_LT(da_coarse, 1e-3) << "no acceleration step of 1 mm/s² or more";
  EXPECT_LT(dw_coarse, 2e-3) << "no angular-velocity step of 2 mrad/s or more";
}

TEST(Trajectory, StartsAndEndsAtRestAndStopsAreReal) {
  const Trajectory trajectory(motion_test::Smooth(motion_test::RealisticPath()), Flat());
  const BodyState start = trajectory.At(0), end = trajectory.At(trajectory.duration_ns());
  EXPECT_EQ(start.v_world.norm(), 0.0);
  EXPECT_EQ(start.a_world.norm(), 0.0);
  EXPECT_EQ(end.v_world.norm(), 0.0);
  EXPECT_EQ(end.a_world.norm(), 0.0);
  double stopped_s = 0.0;  // time inside the stop segment (index 3)
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 10 * kMs) {
    const BodyState s = trajectory.At(t);
    if (s.segment != 3) continue;
    stopped_s += 0.01;
    EXPECT_EQ(s.v_world.norm(), 0.0) << "t " << t * 1e-9;
    EXPECT_EQ(s.omega_body.norm(), 0.0) << "t " << t * 1e-9;
  }
  EXPECT_NEAR(stopped_s, 3.0, 0.02) << "the stop lasts duration_s";
}

TEST(Trajectory, LineReachesCruiseSpeedWithinAccelerationLimit) {
  PathConfig config;
  PathSegment line = Segment(Kind::kLine);
  line.to = {5.0, 0.0};
  config.segments = {line};
  const Trajectory trajectory(motion_test::Smooth(config), Flat());
  double max_speed = 0.0, max_accel = 0.0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 10 * kMs) {
    const BodyState s = trajectory.At(t);
    max_speed = std::max(max_speed, s.v_world.norm());
    max_accel = std::max(max_accel, s.a_world.norm());
  }
  EXPECT_NEAR(max_speed, config.speed_mps, 1e-9);
  EXPECT_LE(max_accel, config.max_accel_mps2 * (1.0 + 1e-6));
  EXPECT_GT(max_accel, 0.99 * config.max_accel_mps2) << "the limit is used, not undershot";
  const BodyState end = trajectory.At(trajectory.duration_ns());
  EXPECT_LT((end.T_world_body.translation() - Eigen::Vector3d(5.0, 0.0, config.body_height_m)).norm(), 1e-9);
  EXPECT_NEAR(trajectory.DistanceAt(trajectory.duration_ns()), 5.0, 1e-9);
  // Ramps of 1.875·v/a each plus the cruise: (5 − 0.375·2)/0.2 + 2·3.75 s.
  EXPECT_NEAR(trajectory.duration_s(), (5.0 - 0.75) / 0.2 + 7.5, 1e-9);
}

TEST(Trajectory, HeadingFollowsTheTangentOnCircleAndFigureEight) {
  PathConfig config;
  config.start = {2.0, 0.0};
  config.start_heading_rad = M_PI / 2;
  PathSegment circle = Segment(Kind::kCircle);
  circle.center = {0.0, 0.0};
  circle.radius_m = 2.0;
  PathSegment eight = Segment(Kind::kFigureEight);
  eight.center = {2.0, 0.0};
  eight.radius_m = 1.5;
  config.segments = {circle, eight};
  const Trajectory trajectory(motion_test::Smooth(config), Flat());
  double max_slip = 0.0, max_radius_error = 0.0, max_yaw_rate = 0.0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 50 * kMs) {
    const BodyState s = trajectory.At(t);
    max_yaw_rate = std::max(max_yaw_rate, std::abs(s.omega_body.z()));
    if (s.segment == 0) {
      max_radius_error = std::max(max_radius_error, std::abs(s.T_world_body.translation().head<2>().norm() - 2.0));
    }
    if (s.v_world.norm() < 0.05) continue;
    const double course = std::atan2(s.v_world.y(), s.v_world.x());
    max_slip = std::max(max_slip, std::abs(std::remainder(course - Yaw(s), 2 * M_PI)));
  }
  std::cout << "[ measured ] side slip " << max_slip << " rad, circle radius error " << max_radius_error
            << " m\n";
  EXPECT_LT(max_slip, 1e-6) << "body x follows the path tangent";
  EXPECT_LT(max_radius_error, 2e-3) << "the circle keeps its radius";
  EXPECT_LE(max_yaw_rate, config.max_yaw_rate_rps * 1.05);
  const BodyState end = trajectory.At(trajectory.duration_ns());
  EXPECT_LT((end.T_world_body.translation().head<2>() - Eigen::Vector2d(2.0, 0.0)).norm(), 1e-9)
      << "the figure-eight ends at its crossing point";
  EXPECT_NEAR(trajectory.DistanceAt(trajectory.duration_ns()), 2 * M_PI * 2.0 + 4 * M_PI * 1.5, 1e-6);
}

TEST(Trajectory, CircleStartingHalfAMillimetreInsideCountsAsOnIt) {
  PathConfig config;
  config.start = {0.0, 0.0};
  PathSegment circle = Segment(Kind::kCircle);
  circle.center = {0.0, 0.9995};  // rover 0.5 mm inside the 1 m circle (e.g. a rounded YAML value)
  circle.radius_m = 1.0;
  config.segments = {circle};
  std::unique_ptr<Trajectory> trajectory;
  ASSERT_NO_THROW(trajectory = std::make_unique<Trajectory>(config, Flat())) << "0.5 mm is on the circle";
  EXPECT_NEAR(trajectory->DistanceAt(trajectory->duration_ns()), 2 * M_PI, 1e-3) << "one loop, no approach";
  config.segments[0].center = {0.0, 0.99};  // 1 cm inside: a real error
  EXPECT_THROW(Trajectory(config, Flat()), std::invalid_argument);
}

TEST(Trajectory, TurnInPlaceRotatesAboutZOnly) {
  PathConfig config;
  PathSegment turn = Segment(Kind::kTurnInPlace);
  turn.angle_rad = -M_PI / 2;
  config.segments = {turn};
  const Trajectory trajectory(motion_test::Smooth(config), Flat());
  double max_rate = 0.0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 20 * kMs) {
    const BodyState s = trajectory.At(t);
    EXPECT_LT(s.T_world_body.translation().head<2>().norm(), 1e-12) << "t " << t * 1e-9;
    EXPECT_LT(s.omega_body.head<2>().norm(), 1e-12) << "t " << t * 1e-9;
    max_rate = std::max(max_rate, std::abs(s.omega_body.z()));
  }
  EXPECT_NEAR(max_rate, config.max_yaw_rate_rps, 1e-9);
  EXPECT_NEAR(Yaw(trajectory.At(trajectory.duration_ns())), -M_PI / 2, 1e-12);
  EXPECT_EQ(trajectory.DistanceAt(trajectory.duration_ns()), 0.0);
}

TEST(Trajectory, WaypointCornersAreBlendedWithoutStopping) {
  PathConfig config;
  PathSegment square = Segment(Kind::kWaypoints);
  square.waypoints = {{4.0, 0.0}, {4.0, 4.0}, {0.0, 4.0}};
  config.segments = {square};
  const Trajectory trajectory(motion_test::Smooth(config), Flat());
  double min_speed = 1e9, max_yaw_rate = 0.0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 20 * kMs) {
    const BodyState s = trajectory.At(t);
    const double d = trajectory.DistanceAt(t);
    if (d > 1.0 && d < trajectory.DistanceAt(trajectory.duration_ns()) - 1.0)
      min_speed = std::min(min_speed, s.v_world.norm());
    max_yaw_rate = std::max(max_yaw_rate, std::abs(s.omega_body.z()));
  }
  EXPECT_GT(min_speed, 0.9 * config.speed_mps) << "corners are driven through, not stopped at";
  EXPECT_LE(max_yaw_rate, config.max_yaw_rate_rps * 1.05);
  EXPECT_LT((trajectory.At(trajectory.duration_ns()).T_world_body.translation().head<2>() -
             Eigen::Vector2d(0.0, 4.0)).norm(), 1e-9);
}

TEST(Trajectory, RevisitWithLateralAndHeadingOffsetInReverse) {
  PathConfig config;
  PathSegment line = Segment(Kind::kLine);
  line.to = {6.0, 0.0};
  PathSegment revisit = Segment(Kind::kRevisit);
  revisit.revisit_segment = 0;
  revisit.lateral_offset_m = 1.0;
  revisit.heading_offset_rad = M_PI / 4;
  revisit.reverse = true;
  config.segments = {line, revisit};
  const Trajectory trajectory(motion_test::Smooth(config), Flat());
  int revisit_samples = 0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 50 * kMs) {
    const BodyState s = trajectory.At(t);
    if (s.segment != 1 || s.v_world.norm() < 0.01 || s.v_world.x() > -0.9 * s.v_world.norm())
      continue;  // not the reversed line (the transit to its start runs along +y)
    ++revisit_samples;
    EXPECT_NEAR(s.T_world_body.translation().y(), 1.0, 1e-9) << "1 m left of the original line";
    EXPECT_NEAR(std::remainder(Yaw(s) - M_PI - M_PI / 4, 2 * M_PI), 0.0, 1e-9) << "heading offset";
  }
  EXPECT_GT(revisit_samples, 300);
  EXPECT_LT((trajectory.At(trajectory.duration_ns()).T_world_body.translation().head<2>() -
             Eigen::Vector2d(0.0, 1.0)).norm(), 1e-9);
}

}  // namespace
}  // namespace regolith::sim

namespace regolith::sim {
namespace {

TEST(Trajectory, RevisitOfWaypointsWithLateralOffsetKeepsParallelLines) {
  PathConfig config;
  PathSegment corner = Segment(Kind::kWaypoints);
  corner.waypoints = {{5.0, 0.0}, {5.0, 5.0}};
  PathSegment back = Segment(Kind::kLine);
  back.to = {0.0, 3.0};
  PathSegment revisit = Segment(Kind::kRevisit);
  revisit.revisit_segment = 0;
  revisit.lateral_offset_m = -0.5;  // to the right of the original
  config.segments = {corner, back, revisit};
  const Trajectory trajectory(motion_test::Smooth(config), Flat());
  int on_first = 0, on_second = 0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 50 * kMs) {
    const BodyState s = trajectory.At(t);
    const Eigen::Vector3d p = s.T_world_body.translation();
    if (s.segment != 2 || s.v_world.norm() < 0.15) continue;  // cruising on the revisit (or transit)
    if (std::abs(s.v_world.y()) < 1e-9 && s.v_world.x() > 0.0 && p.x() < 4.0) {
      ++on_first;
      EXPECT_NEAR(p.y(), -0.5, 1e-9) << "first leg, 0.5 m to the right; x " << p.x();
    } else if (std::abs(s.v_world.x()) < 1e-9 && s.v_world.y() > 0.0 && p.y() > 1.0) {
      ++on_second;
      EXPECT_NEAR(p.x(), 5.5, 1e-9) << "second leg, 0.5 m to the right; y " << p.y();
    }
  }
  EXPECT_GT(on_first, 50);
  EXPECT_GT(on_second, 50);
}

TEST(Trajectory, RevisitOfACircleWithOffsetChangesItsRadius) {
  PathConfig config;
  config.start = {2.0, 0.0};
  config.start_heading_rad = M_PI / 2;
  PathSegment circle = Segment(Kind::kCircle);
  circle.radius_m = 2.0;
  PathSegment revisit = Segment(Kind::kRevisit);
  revisit.revisit_segment = 0;
  revisit.lateral_offset_m = 0.5;  // to the left, towards the centre of a ccw circle
  config.segments = {circle, revisit};
  const Trajectory trajectory(motion_test::Smooth(config), Flat());
  double max_error = 0.0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 50 * kMs) {
    const BodyState s = trajectory.At(t);
    if (s.segment != 1 || s.v_world.norm() < 0.1 || std::abs(s.omega_body.z()) < 0.05) continue;  // not the transit
    max_error = std::max(max_error, std::abs(s.T_world_body.translation().head<2>().norm() - 1.5));
  }
  EXPECT_LT(max_error, 2e-3) << "the revisit runs on the circle of radius 1.5 m";
  EXPECT_NEAR(trajectory.DistanceAt(trajectory.duration_ns()), 2 * M_PI * 2.0 + 0.5 + 2 * M_PI * 1.5, 1e-6)
      << "circle, 0.5 m transit inwards, smaller circle";
}

}  // namespace
}  // namespace regolith::sim

namespace regolith::sim {
namespace {

TEST(Trajectory, RevisitWithACrossAngleCrossesTheOriginalAtItsMidpoint) {
  PathConfig config;
  PathSegment line = Segment(Kind::kLine);
  line.to = {8.0, 0.0};  // midpoint (4, 0)
  PathSegment revisit = Segment(Kind::kRevisit);
  revisit.revisit_segment = 0;
  revisit.cross_angle_rad = M_PI / 3;
  config.segments = {line, revisit};
  const Trajectory trajectory(motion_test::Smooth(config), Flat());
  const Eigen::Vector2d pivot(4.0, 0.0), direction(std::cos(M_PI / 3), std::sin(M_PI / 3));
  int on_crossing = 0;
  for (int64_t t = 0; t <= trajectory.duration_ns(); t += 50 * kMs) {
    const BodyState s = trajectory.At(t);
    const Eigen::Vector2d v = s.v_world.head<2>();
    if (s.segment != 1 || v.norm() < 0.15 || v.normalized().dot(direction) < 1.0 - 1e-9) continue;
    ++on_crossing;
    const Eigen::Vector2d d = s.T_world_body.translation().head<2>() - pivot;
    EXPECT_NEAR(d.x() * direction.y() - d.y() * direction.x(), 0.0, 1e-9) << "on the line through (4, 0) at 60°";
    EXPECT_NEAR(std::remainder(Yaw(s) - M_PI / 3, 2 * M_PI), 0.0, 1e-9) << "driving along it, body aligned";
  }
  EXPECT_GT(on_crossing, 200);
  EXPECT_LT((trajectory.At(trajectory.duration_ns()).T_world_body.translation().head<2>() -
             (pivot + 4.0 * direction)).norm(), 1e-9) << "ends 4 m past the crossing";
}

}  // namespace
}  // namespace regolith::sim
