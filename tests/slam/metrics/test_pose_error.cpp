#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "slam/metrics/pose_error.h"

namespace regolith::slam {
namespace {

Eigen::Isometry3d MakePose(double yaw, double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TEST(PoseError, KnownOffsetGivesItsNormAndAngle) {
  const Eigen::Isometry3d gt = MakePose(0.3, 1, 2, 3);
  const Eigen::Isometry3d err = MakePose(0.1, 0.3, 0.0, 0.4);
  const PoseError e = ComputePoseError(err * gt, gt);
  EXPECT_NEAR(e.position_m, 0.5, 1e-12);
  EXPECT_NEAR(e.z_m, 0.4, 1e-12);
  EXPECT_NEAR(e.angle_rad, 0.1, 1e-9);
}

TEST(PoseError, AteIsZeroForARigidlyMovedTrajectoryAndRmseIsNot) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 5);
  std::vector<Eigen::Isometry3d> gt, est;
  const Eigen::Isometry3d offset = MakePose(0.7, 2.0, -1.0, 0.5);
  for (int i = 0; i < 50; ++i) {
    gt.push_back(MakePose(u(rng), u(rng), u(rng), u(rng)));
    est.push_back(offset * gt.back());
  }
  EXPECT_NEAR(AteRmse(est, gt), 0.0, 1e-9) << "alignment must absorb a rigid offset";
  EXPECT_GT(ComputeRmse(est, gt).position_m, 0.5) << "per-pose RMSE is not aligned";
  const RpeResult rpe = Rpe(est, gt, 1);
  EXPECT_NEAR(rpe.translation_rmse_m, 0.0, 1e-9);
  EXPECT_EQ(rpe.count, 49);
}

TEST(PoseError, AteMatchesKnownNoise) {
  std::vector<Eigen::Isometry3d> gt, est;
  for (int i = 0; i < 40; ++i) {
    gt.push_back(MakePose(0, i * 0.5, std::sin(i * 0.3), 0));
    Eigen::Isometry3d e = gt.back();
    e.translation().z() += (i % 2 == 0) ? 0.1 : -0.1;  // zero-mean, rotation-free offset
    est.push_back(e);
  }
  EXPECT_NEAR(AteRmse(est, gt), 0.1, 2e-3);
}

TEST(PoseError, MismatchedSizesAreAnError) {
  EXPECT_THROW(AteRmse({MakePose(0, 0, 0, 0)}, {}), std::invalid_argument);
  EXPECT_THROW(Rpe({}, {}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace regolith::slam
