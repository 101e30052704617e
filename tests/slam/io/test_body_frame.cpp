// A dataset's declared body frame moved to the IMU (slam/io/body_frame.h), against a motion
// whose IMU pose and velocity are known in closed form: the body turns about its z axis at a
// steadily growing rate while it drives in a straight line.
#include <gtest/gtest.h>

#include <cmath>

#include "slam/io/body_frame.h"

namespace regolith::slam::io {
namespace {

constexpr double kRate = 0.5;        // at t = 0 [rad/s]
constexpr double kAcceleration = 1.0;  // of the rate [rad/s²]: differences must be second order
const Eigen::Vector3d kVelocity(0.2, -0.1, 0.05);  // [m/s]

Eigen::Isometry3d BodyAt(double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(kRate * t + 0.5 * kAcceleration * t * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.0, 2.0, 0.3) + kVelocity * t;
  return T;
}

std::vector<GroundTruthPose> BodyTruth(bool with_velocity) {
  std::vector<GroundTruthPose> truth;
  for (int k = 0; k <= 400; ++k) {  // 2 s at 200 Hz
    GroundTruthPose g;
    g.t_ns = 1700000000000000000LL + k * 5000000LL;
    g.T_world_body = BodyAt(k * 0.005);
    if (with_velocity) g.v_world = kVelocity;
    g.gyro_bias = Eigen::Vector3d(1e-3, 2e-3, 3e-3);
    truth.push_back(g);
  }
  return truth;
}

Eigen::Isometry3d ImuInBody() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.3, -0.1, 0.2);
  return T;
}

TEST(BodyFrame, PosesAndVelocitiesAreTheImusAtEverySample) {
  const Eigen::Isometry3d T_body_imu = ImuInBody();
  const std::vector<GroundTruthPose> imu_truth = GroundTruthOfImu(BodyTruth(true), T_body_imu);
  ASSERT_EQ(imu_truth.size(), 401u);
  for (size_t k = 0; k < imu_truth.size(); ++k) {
    SCOPED_TRACE(k);
    const double t = k * 0.005;
    const Eigen::Isometry3d T_world_imu = BodyAt(t) * T_body_imu;
    EXPECT_LT((imu_truth[k].T_world_body.matrix() - T_world_imu.matrix()).norm(), 1e-12);
    // d/dt (p_B + R_B·p_B_imu) = v_B + R_B·(ω × p_B_imu), with ω = (0, 0, kRate + kAcceleration·t) in B.
    const Eigen::Vector3d omega(0, 0, kRate + kAcceleration * t);
    const Eigen::Vector3d v_imu = kVelocity + BodyAt(t).linear() * omega.cross(T_body_imu.translation());
    EXPECT_LT((imu_truth[k].v_world - v_imu).norm(), 1e-9);
    EXPECT_EQ(imu_truth[k].gyro_bias, Eigen::Vector3d(1e-3, 2e-3, 3e-3)) << "the IMU's bias already";
  }
}

TEST(BodyFrame, IdentityLeavesTheTruthAsItIs) {
  const std::vector<GroundTruthPose> body = BodyTruth(true);
  const std::vector<GroundTruthPose> same = GroundTruthOfImu(body, Eigen::Isometry3d::Identity());
  ASSERT_EQ(same.size(), body.size());
  for (size_t k = 0; k < body.size(); ++k) {
    EXPECT_EQ(same[k].T_world_body.matrix(), body[k].T_world_body.matrix());
    EXPECT_EQ(same[k].v_world, body[k].v_world);
  }
  EXPECT_TRUE(IsIdentity(Eigen::Isometry3d::Identity()));
  EXPECT_FALSE(IsIdentity(ImuInBody()));
}

TEST(BodyFrame, AFileWithoutVelocitiesGetsNone) {
  const std::vector<GroundTruthPose> imu_truth = GroundTruthOfImu(BodyTruth(false), ImuInBody());
  for (const GroundTruthPose& g : imu_truth) EXPECT_TRUE(g.v_world.isZero(0.0)) << "no velocity invented";
}

}  // namespace
}  // namespace regolith::slam::io
