// IMU: strapdown integration of the noise-free IMU reproduces the trajectory; the noise model
// follows Kalibr's white-noise and random-walk densities.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/motion/imu.h"
#include "tests/sim/motion/motion_test_util.h"

namespace regolith::sim {
namespace {

using motion_test::IntegrateRk4;
using motion_test::MakeGround;
using motion_test::NavState;

PathConfig StandStill(double seconds) {
  PathConfig config;
  PathSegment stop;
  stop.kind = PathSegment::Kind::kStop;
  stop.duration_s = seconds;
  config.segments.push_back(stop);
  return config;
}

TEST(Imu, IntegratingNoiseFreeImuReproducesTrajectory) {
  const terrain::Heightfield ground = MakeGround(motion_test::Undulating);
  const Trajectory trajectory(motion_test::RealisticPath(), ground);
  ASSERT_GE(trajectory.duration_s(), 60.0);
  ImuConfig config;
  config.noise = false;
  std::vector<ImuMeasurement> imu = SimulateImu(trajectory, config, 1);
  imu.resize(static_cast<size_t>(60.0 * config.rate_hz) + 1);  // the first 60 s
  const BodyState s0 = trajectory.At(0);
  const NavState initial{Eigen::Quaterniond(s0.T_world_body.linear()), s0.T_world_body.translation(),
                         s0.v_world};
  const std::vector<NavState> nav = IntegrateRk4(initial, imu);
  double max_position_error = 0.0, max_angle_error = 0.0;
  for (size_t k = 0; k < imu.size(); ++k) {
    const BodyState truth = trajectory.At(imu[k].t_ns);
    max_position_error = std::max(max_position_error, (nav[k].p_world - truth.T_world_body.translation()).norm());
    max_angle_error = std::max(
        max_angle_error, Eigen::AngleAxisd(nav[k].q_world_body.toRotationMatrix().transpose() *
                                           truth.T_world_body.linear()).angle());
  }
  std::cout << "[ measured ] RK4 over 60 s at " << config.rate_hz << " Hz: max position error "
            << max_position_error << " m, max rotation error " << max_angle_error * 180.0 / M_PI
            << " deg, driven " << trajectory.DistanceAt(imu.back().t_ns) << " m\n";
  EXPECT_LT(max_position_error, 0.01) << "strapdown position drift over 60 s";
  EXPECT_LT(max_angle_error, 0.1 * M_PI / 180.0) << "strapdown attitude drift over 60 s";
}

TEST(Imu, AtRestMeasuresGravityInTheBodyFrame) {
  const terrain::Heightfield ground = MakeGround([](double x, double y) { return 0.2 * x - 0.1 * y; });
  const Trajectory trajectory(StandStill(1.0), ground);
  ImuConfig config;
  config.noise = false;
  for (const ImuMeasurement& m : SimulateImu(trajectory, config, 3)) {
    const Eigen::Matrix3d R = trajectory.At(m.t_ns).T_world_body.linear();
    EXPECT_LT((m.accel - R.transpose() * Eigen::Vector3d(0, 0, 9.81)).norm(), 1e-12) << "t_ns " << m.t_ns;
    EXPECT_LT(m.gyro.norm(), 1e-15) << "t_ns " << m.t_ns;
  }
}

TEST(Imu, AllanDeviationAtOneSecondMatchesNoiseDensity) {
  const terrain::Heightfield ground = MakeGround([](double, double) { return 0.0; });
  const Trajectory trajectory(StandStill(600.0), ground);
  const ImuConfig config;
  const std::vector<ImuMeasurement> imu = SimulateImu(trajectory, config, 7);
  const int m = static_cast<int>(config.rate_hz);  // τ = 1 s
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> gyro, accel;
    for (const ImuMeasurement& s : imu) {
      gyro.push_back(s.gyro[axis]);
      accel.push_back(s.accel[axis]);
    }
    // At τ = 1 s white noise gives σ; the bias walk adds σ_b·√(τ/3) in quadrature (IEEE 952):
    // 0.2 % for the gyro, but 32 % for the ADIS16448 accelerometer.
    const double gyro_ratio = motion_test::AllanDeviation(gyro, 1.0 / config.rate_hz, m) / config.gyro_noise_density;
    const double accel_model = std::hypot(config.accel_noise_density, config.accel_random_walk / std::sqrt(3.0));
    const double accel_ratio = motion_test::AllanDeviation(accel, 1.0 / config.rate_hz, m) / accel_model;
    std::cout << "[ measured ] axis " << axis << ": ADEV(1 s)/σ gyro " << gyro_ratio
              << ", accel ADEV(1 s)/√(σ² + σ_b²/3) " << accel_ratio << "\n";
    EXPECT_NEAR(gyro_ratio, 1.0, 0.1) << "gyro axis " << axis;
    EXPECT_NEAR(accel_ratio, 1.0, 0.1) << "accel axis " << axis;
  }
}

TEST(Imu, BiasRandomWalkGrowsWithSquareRootOfTime) {
  const terrain::Heightfield ground = MakeGround([](double, double) { return 0.0; });
  const Trajectory trajectory(StandStill(40.0), ground);
  ImuConfig config;
  config.rate_hz = 100.0;
  const std::vector<double> times = {5.0, 10.0, 20.0, 40.0};
  std::vector<double> gyro_sq(times.size(), 0.0), accel_sq(times.size(), 0.0);
  const int seeds = 200;
  for (int seed = 0; seed < seeds; ++seed) {
    const std::vector<ImuMeasurement> imu = SimulateImu(trajectory, config, 1000 + seed);
    for (size_t i = 0; i < times.size(); ++i) {
      const ImuMeasurement& m = imu[static_cast<size_t>(times[i] * config.rate_hz)];
      gyro_sq[i] += (m.gyro_bias - imu[0].gyro_bias).squaredNorm();
      accel_sq[i] += (m.accel_bias - imu[0].accel_bias).squaredNorm();
    }
  }
  for (size_t i = 0; i < times.size(); ++i) {
    const double gyro_ratio = std::sqrt(gyro_sq[i] / (3.0 * seeds)) / (config.gyro_random_walk * std::sqrt(times[i]));
    const double accel_ratio =
        std::sqrt(accel_sq[i] / (3.0 * seeds)) / (config.accel_random_walk * std::sqrt(times[i]));
    std::cout << "[ measured ] t = " << times[i] << " s: ensemble std / (σ_b·√t) gyro " << gyro_ratio
              << ", accel " << accel_ratio << "\n";
    EXPECT_NEAR(gyro_ratio, 1.0, 0.1) << "gyro bias at t = " << times[i];
    EXPECT_NEAR(accel_ratio, 1.0, 0.1) << "accel bias at t = " << times[i];
  }
}

TEST(Imu, SeededAndDeterministic) {
  const terrain::Heightfield ground = MakeGround([](double, double) { return 0.0; });
  const Trajectory trajectory(StandStill(2.0), ground);
  const ImuConfig config;
  const auto a = SimulateImu(trajectory, config, 5), b = SimulateImu(trajectory, config, 5);
  const auto c = SimulateImu(trajectory, config, 6);
  ASSERT_EQ(a.size(), 401u) << "2 s at 200 Hz, both ends included";
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].t_ns, b[k].t_ns);
    EXPECT_EQ(a[k].gyro, b[k].gyro) << "sample " << k;
    EXPECT_EQ(a[k].accel, b[k].accel) << "sample " << k;
  }
  EXPECT_NE(a[10].gyro, c[10].gyro) << "another seed gives other noise";
  EXPECT_EQ(a[200].t_ns, 1000000000) << "timestamps at exactly 1/rate";
}

TEST(Imu, InvalidConfigThrowsNamingTheField) {
  const terrain::Heightfield ground = MakeGround([](double, double) { return 0.0; });
  const Trajectory trajectory(StandStill(1.0), ground);
  ImuConfig config;
  config.rate_hz = 0.0;
  EXPECT_THROW(SimulateImu(trajectory, config, 1), std::invalid_argument);
  config = ImuConfig();
  config.gyro_random_walk = -1.0;
  std::string why;
  EXPECT_FALSE(config.IsValid(&why));
  EXPECT_NE(why.find("gyro_random_walk"), std::string::npos) << why;
}

// The declared body frame of written datasets: R_B_imu = Rz(yaw)·Ry(pitch)·Rx(roll), position as
// given, identity by default.
TEST(DatasetBodyFrame, AnglesFollowTheZyxConvention) {
  DatasetBodyFrame f;
  EXPECT_EQ(f.T_body_imu().matrix(), Eigen::Matrix4d::Identity());
  f.imu_position_m = Eigen::Vector3d(0.1, -0.2, 0.3);
  f.imu_yaw_rad = M_PI / 2;
  EXPECT_LT((f.T_body_imu().linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_EQ(f.T_body_imu().translation(), f.imu_position_m);
  f.imu_yaw_rad = 0.0;
  f.imu_pitch_rad = M_PI / 6;
  EXPECT_LT((f.T_body_imu().linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d(std::sqrt(0.75), 0, -0.5)).norm(), 1e-12);
  f.imu_pitch_rad = 0.0;
  f.imu_roll_rad = M_PI / 2;
  EXPECT_LT((f.T_body_imu().linear() * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  // Roll is applied first: roll 90° then yaw 90° takes y to z, and x to y.
  f.imu_yaw_rad = M_PI / 2;
  EXPECT_LT((f.T_body_imu().linear() * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((f.T_body_imu().linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  std::string why;
  f.imu_pitch_rad = 2.0;  // beyond ±90°
  EXPECT_FALSE(f.IsValid(&why));
  EXPECT_NE(why.find("imu_pitch_deg"), std::string::npos) << why;
}

}  // namespace
}  // namespace regolith::sim
