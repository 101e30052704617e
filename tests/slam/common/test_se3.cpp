// SE(3) utilities: Exp/Log round trips, the adjoint identity, and first-order ⊕/⊖/inverse
// covariances against Monte-Carlo estimates.
#include "slam/common/se3.h"

#include <gtest/gtest.h>

#include <limits>

#include <Eigen/Cholesky>
#include <random>

namespace regolith::slam {
namespace {

Vector6d RandomXi(std::mt19937_64& rng, double rot_scale, double trans_scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6d xi;
  for (int i = 0; i < 3; ++i) xi(i) = rot_scale * u(rng);
  for (int i = 3; i < 6; ++i) xi(i) = trans_scale * u(rng);
  return xi;
}

Matrix6d RandomCovariance(std::mt19937_64& rng, double rot_sigma, double trans_sigma) {
  std::normal_distribution<double> n(0.0, 1.0);
  Matrix6d A;
  for (int i = 0; i < 36; ++i) A(i) = n(rng);
  Vector6d s;
  s << Eigen::Vector3d::Constant(rot_sigma), Eigen::Vector3d::Constant(trans_sigma);
  const Matrix6d C = (A * A.transpose() / 6.0 + 0.2 * Matrix6d::Identity());
  return s.asDiagonal() * C * s.asDiagonal();
}

Vector6d Sample(std::mt19937_64& rng, const Matrix6d& L) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector6d z;
  for (int i = 0; i < 6; ++i) z(i) = n(rng);
  return L * z;
}

// Whitens the Monte-Carlo covariance with the analytic one: ≈ I when they agree.
double MaxWhitenedDeviation(const Matrix6d& analytic, const Matrix6d& monte_carlo) {
  const Matrix6d L = analytic.llt().matrixL();
  const Matrix6d Linv = L.inverse();
  return (Linv * monte_carlo * Linv.transpose() - Matrix6d::Identity()).cwiseAbs().maxCoeff();
}

void ExpectPoseNear(const Eigen::Isometry3d& expected, const Eigen::Isometry3d& actual,
                    double rot_tol, double trans_tol, const std::string& context) {
  const Vector6d err = Ominus(actual, expected);
  EXPECT_LT(err.head<3>().norm(), rot_tol) << context;
  EXPECT_LT(err.tail<3>().norm(), trans_tol) << context;
}

TEST(Se3, ExpLogRoundTrip) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    // Angles up to ~3 rad (just below π) and tiny ones exercise both branches.
    const double rot_scale = (i % 4 == 0) ? 1e-7 : 1.7;
    const Vector6d xi = RandomXi(rng, rot_scale, 5.0);
    const Vector6d back = LogSE3(ExpSE3(xi));
    EXPECT_LT((back - xi).norm(), 1e-9) << "i=" << i << " xi=" << xi.transpose();
    const Eigen::Isometry3d T = ExpSE3(RandomXi(rng, 1.7, 5.0));
    ExpectPoseNear(T, ExpSE3(LogSE3(T)), 1e-9, 1e-9, "Exp(Log(T)) i=" + std::to_string(i));
  }
}

TEST(Se3, ExpSO3MatchesAngleAxisAndLogNearPi) {
  const Vector3d axis = Vector3d(1.0, -2.0, 0.5).normalized();
  for (double angle : {0.0, 1e-9, 0.3, 2.0, M_PI - 1e-6}) {
    const Matrix3d R = ExpSO3(angle * axis);
    EXPECT_LT((R - Eigen::AngleAxisd(angle, axis).toRotationMatrix()).norm(), 1e-12) << angle;
    EXPECT_LT((LogSO3(R) - angle * axis).norm(), 1e-8) << angle;
  }
  EXPECT_THROW(LogSO3(2.0 * Matrix3d::Identity()), std::invalid_argument);
}

TEST(Se3, AdjointMovesPerturbationAcross) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Isometry3d T = ExpSE3(RandomXi(rng, 1.5, 4.0));
    const Vector6d xi = RandomXi(rng, 0.5, 1.0);
    ExpectPoseNear(ExpSE3(Adjoint(T) * xi) * T, T * ExpSE3(xi), 1e-9, 1e-9,
                   "T·Exp(ξ) = Exp(Ad(T)ξ)·T, i=" + std::to_string(i));
  }
}

TEST(Se3, OplusOminusInverse) {
  std::mt19937_64 rng(3);
  const Eigen::Isometry3d Ta = ExpSE3(RandomXi(rng, 1.0, 3.0));
  const Eigen::Isometry3d Tb = ExpSE3(RandomXi(rng, 1.0, 3.0));
  ExpectPoseNear(Ta, Oplus(Tb, Ominus(Ta, Tb)), 1e-9, 1e-9, "Tb ⊕ (Ta ⊖ Tb) = Ta");
}

constexpr int kSamples = 20000;
constexpr double kMcTol = 0.06;  // ~6σ of a whitened sample-covariance entry at 20000 samples,
                                 // plus the second-order terms at these small sigmas

TEST(Se3, ComposeCovarianceMatchesMonteCarlo) {
  std::mt19937_64 rng(42);
  UncertainPose a_b{ExpSE3(RandomXi(rng, 1.0, 3.0)), RandomCovariance(rng, 0.01, 0.03)};
  UncertainPose b_c{ExpSE3(RandomXi(rng, 1.0, 3.0)), RandomCovariance(rng, 0.015, 0.02)};
  const UncertainPose a_c = Compose(a_b, b_c);
  ExpectPoseNear(a_b.T * b_c.T, a_c.T, 1e-12, 1e-12, "mean of ⊕");
  const Matrix6d La = a_b.cov.llt().matrixL(), Lb = b_c.cov.llt().matrixL();
  Matrix6d mc = Matrix6d::Zero();
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::Isometry3d T = Oplus(a_b.T, Sample(rng, La)) * Oplus(b_c.T, Sample(rng, Lb));
    const Vector6d e = Ominus(T, a_c.T);
    mc += e * e.transpose();
  }
  mc /= kSamples;
  EXPECT_LT(MaxWhitenedDeviation(a_c.cov, mc), kMcTol) << "analytic\n"
                                                        << a_c.cov << "\nmc\n" << mc;
}

TEST(Se3, BetweenCovarianceMatchesMonteCarloWithCrossTerms) {
  std::mt19937_64 rng(43);
  const Eigen::Isometry3d T_wa = ExpSE3(RandomXi(rng, 1.0, 5.0));
  const Eigen::Isometry3d T_wb = ExpSE3(RandomXi(rng, 1.0, 5.0));
  // A joint 12×12 covariance with correlation between a and b, as a graph marginal has.
  Eigen::Matrix<double, 12, 12> joint = Eigen::Matrix<double, 12, 12>::Zero();
  const Matrix6d Ca = RandomCovariance(rng, 0.01, 0.03), Cb = RandomCovariance(rng, 0.01, 0.03);
  joint.topLeftCorner<6, 6>() = Ca;
  joint.bottomRightCorner<6, 6>() = Cb;
  joint.topRightCorner<6, 6>() =
      0.5 * Matrix6d(Ca.llt().matrixL()) * Matrix6d(Cb.llt().matrixL()).transpose();
  joint.bottomLeftCorner<6, 6>() = joint.topRightCorner<6, 6>().transpose();
  const UncertainPose a_b = Between({T_wa, Ca}, {T_wb, Cb}, joint.topRightCorner<6, 6>());
  ExpectPoseNear(T_wa.inverse() * T_wb, a_b.T, 1e-12, 1e-12, "mean of ⊖");
  const Eigen::Matrix<double, 12, 12> L = joint.llt().matrixL();
  std::normal_distribution<double> n(0.0, 1.0);
  Matrix6d mc = Matrix6d::Zero();
  for (int i = 0; i < kSamples; ++i) {
    Eigen::Matrix<double, 12, 1> z;
    for (int k = 0; k < 12; ++k) z(k) = n(rng);
    const Eigen::Matrix<double, 12, 1> x = L * z;
    const Eigen::Isometry3d T = Oplus(T_wa, x.head<6>()).inverse() * Oplus(T_wb, x.tail<6>());
    const Vector6d e = Ominus(T, a_b.T);
    mc += e * e.transpose();
  }
  mc /= kSamples;
  EXPECT_LT(MaxWhitenedDeviation(a_b.cov, mc), kMcTol) << "analytic\n"
                                                        << a_b.cov << "\nmc\n" << mc;
}

TEST(Se3, InverseCovarianceMatchesMonteCarlo) {
  std::mt19937_64 rng(44);
  const UncertainPose a_b{ExpSE3(RandomXi(rng, 1.0, 5.0)), RandomCovariance(rng, 0.01, 0.03)};
  const UncertainPose b_a = Inverse(a_b);
  const Matrix6d L = a_b.cov.llt().matrixL();
  Matrix6d mc = Matrix6d::Zero();
  for (int i = 0; i < kSamples; ++i) {
    const Vector6d e = Ominus(Oplus(a_b.T, Sample(rng, L)).inverse(), b_a.T);
    mc += e * e.transpose();
  }
  mc /= kSamples;
  EXPECT_LT(MaxWhitenedDeviation(b_a.cov, mc), kMcTol) << "analytic\n"
                                                        << b_a.cov << "\nmc\n" << mc;
  EXPECT_TRUE(IsCovariance(b_a.cov));
}

TEST(Covariance, ErrorsNameNonFiniteAndIndefiniteMatricesAndWorstSigmaPropagatesNaN) {
  Matrix6d cov = Matrix6d::Identity() * 1e-4;
  EXPECT_EQ(CovarianceError(cov), "");
  cov(3, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(CovarianceError(cov).find("non-finite entry (3, 3)"), std::string::npos) << CovarianceError(cov);
  cov = Matrix6d::Identity() * 1e-4;
  cov(4, 4) = -1e-5;  // indefinite: a clamp would hide it
  EXPECT_NE(CovarianceError(cov).find("indefinite"), std::string::npos) << CovarianceError(cov);
  cov(4, 4) = 1e-4;
  cov(0, 5) = 1e-3;  // asymmetric
  EXPECT_NE(CovarianceError(cov).find("not symmetric"), std::string::npos) << CovarianceError(cov);
  Matrix3d block = Matrix3d::Identity() * 0.04;
  EXPECT_NEAR(WorstSigma(block), 0.2, 1e-12);
  block(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(WorstSigma(block))) << "a NaN block must not look like σ = 0";
  EXPECT_FALSE(WorstSigma(block) <= 0.25) << "so that `!(σ <= bound)` fires";
}

TEST(StereoCalibration, IsValidNamesTheBadField) {
  StereoCalibration c;
  c.width = 688;
  c.height = 512;
  c.K << 580, 0, 344, 0, 580, 256, 0, 0, 1;
  c.baseline_m = 0.09;
  std::string why;
  EXPECT_TRUE(c.IsValid(&why)) << why;
  c.baseline_m = 0.0;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("baseline_m"), std::string::npos) << why;
}

}  // namespace
}  // namespace regolith::slam
