// Correspondences guided by the prior (guided_correspondences.h) on a synthetic rocky submap and
// a moved noisy copy with a known relative pose: a vague prior gives the plain exact search, a
// right prior keeps the right correspondences, a rotated prior keeps them through the rotation
// part of the gate, a wrong prior keeps none of them, and the matcher closes with the guide on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "slam/loop/match3d/correspondences.h"
#include "slam/loop/match3d/guided_correspondences.h"
#include "slam/loop/match3d/match3d_matcher.h"
#include "tests/slam/loop/match3d/synthetic_submap.h"

namespace regolith::slam {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRightM = 0.1;  // a correspondence is right when the true pose puts its keypoints this close

struct Pair {
  SubmapFeaturesPtr query, match;
  Eigen::Isometry3d T_query_match;
};

const Pair& MovedPair() {
  static const Pair pair = [] {
    // BOARD frames: ambiguous descriptors, which the guided search is for. With the default
    // world-axis frames the plain search is already right for 50 of 55 on this copy.
    Match3dConfig config;
    config.features.lrf = "board";
    const Cloud::Ptr scene = testing::RockyScene(3);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(5.0 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.25, -0.15, 0.05);
    return Pair{ComputeSubmapFeatures(0, *testing::MovedNoisy(*scene, Eigen::Isometry3d::Identity(), 0.002, 12), config),
                ComputeSubmapFeatures(1, *testing::MovedNoisy(*scene, T.inverse(), 0.002, 11), config), T};
  }();
  return pair;
}

UncertainPose Prior(const Eigen::Isometry3d& T, double sigma_rad, double sigma_m) {
  UncertainPose p{T, Matrix6d::Zero()};
  p.cov.diagonal() << Eigen::Vector3d::Constant(sigma_rad * sigma_rad), Eigen::Vector3d::Constant(sigma_m * sigma_m);
  return p;
}

int Right(const DescriptorMatches& m, const Pair& pair) {
  int right = 0;
  for (const auto& c : *m.correspondences) {  // index_query = match keypoint, index_match = query keypoint
    const Eigen::Vector3d p = pair.T_query_match * (*pair.match->keypoints)[c.index_query].getVector3fMap().cast<double>();
    right += (p - (*pair.query->keypoints)[c.index_match].getVector3fMap().cast<double>()).norm() < kRightM;
  }
  return right;
}

// The gate's covariance against the scatter of T·Exp(ξ)·p for ξ ~ N(0, Σ), with rotation and
// translation correlated as in a real prior (an uncertain heading about a point 3 m away).
TEST(Match3dGuided, PointCovarianceMatchesTheScatterOfPerturbedPoses) {
  UncertainPose prior;
  prior.T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.3, 1.0).normalized()).toRotationMatrix();
  prior.T.translation() = Eigen::Vector3d(1.0, -2.0, 0.3);
  Eigen::Matrix<double, 6, 3> G;  // ξ = G·n: heading about c = (3, 1, 0) plus a little of everything
  G.topRows<3>() = Eigen::Matrix3d::Identity() * 0.02;
  G.bottomRows<3>() = Hat(Eigen::Vector3d(3.0, 1.0, 0.0)) * 0.02;
  prior.cov = G * G.transpose() + 1e-5 * Matrix6d::Identity();
  const Eigen::LLT<Matrix6d> llt(prior.cov);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(2.0, -1.0, 0.5), Eigen::Vector3d(-3.0, 2.0, 0.2)}) {
    const Eigen::Vector3d mean = prior.T * p;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    constexpr int kSamples = 20000;
    for (int i = 0; i < kSamples; ++i) {
      Vector6d n;
      for (int k = 0; k < 6; ++k) n[k] = normal(rng);
      const Eigen::Vector3d e = Oplus(prior.T, llt.matrixL() * n) * p - mean;
      scatter += e * e.transpose() / kSamples;
    }
    const Eigen::Matrix3d S = PointCovarianceUnderPrior(prior, p);
    EXPECT_LT((S - scatter).norm(), 0.05 * scatter.norm()) << "p = " << p.transpose() << "\nS =\n" << S << "\nscatter =\n" << scatter;
  }
}

// Every query keypoint against every match keypoint: the gate test itself, no search structure.
std::vector<int> BruteForceGuided(const Pair& pair, const UncertainPose& prior, const Match3dConfig& config) {
  const double chi2 = ChiSquare3Quantile(config.prior_quantile);
  const double s2 = config.hypothesis_sigma_m * config.hypothesis_sigma_m;
  std::vector<int> nearest(pair.query->size(), -1);
  for (size_t i = 0; i < pair.query->size(); ++i) {
    const Eigen::Vector3d x = (*pair.query->keypoints)[i].getVector3fMap().cast<double>();
    float best = std::numeric_limits<float>::infinity();
    for (size_t j = 0; j < pair.match->size(); ++j) {
      const Eigen::Vector3d p = (*pair.match->keypoints)[j].getVector3fMap().cast<double>();
      const Eigen::Matrix3d S = PointCovarianceUnderPrior(prior, p) + s2 * Eigen::Matrix3d::Identity();
      const Eigen::Vector3d e = x - prior.T * p;
      if (e.dot(S.inverse() * e) > chi2) continue;
      float d2 = 0.0f;
      for (int k = 0; k < kCshotSize; ++k) {
        const float d = pair.query->descriptors[i * kCshotSize + k] - pair.match->descriptors[j * kCshotSize + k];
        d2 += d * d;
      }
      if (d2 < best) best = d2, nearest[i] = static_cast<int>(j);
    }
  }
  return nearest;
}

TEST(Match3dGuided, TheSearchFindsExactlyTheGatesMembers) {
  const Pair& pair = MovedPair();
  const Match3dConfig config;
  Eigen::Isometry3d off = pair.T_query_match;
  off.translation() += Eigen::Vector3d(0.2, -0.1, 0.0);
  UncertainPose anisotropic = Prior(off, 0.05, 0.05);
  anisotropic.cov(3, 3) = 0.3;
  for (const UncertainPose& prior : {Prior(off, 0.0, 0.3), Prior(off, 0.1, 0.05), anisotropic}) {
    const std::vector<int> reference = BruteForceGuided(pair, prior, config);
    EXPECT_EQ(MatchDescriptorsGuided(*pair.query, *pair.match, prior, config).nearest, reference);
    EXPECT_GT(std::count_if(reference.begin(), reference.end(), [](int j) { return j >= 0; }), 20);
  }
}

TEST(Match3dGuided, AVaguePriorGivesThePlainExactSearch) {
  const Pair& pair = MovedPair();
  const Match3dConfig config;
  ASSERT_GT(pair.query->size(), 20u);
  const DescriptorMatches exact = MatchDescriptors(*pair.query, *pair.match, config, true);
  const DescriptorMatches guided =
      MatchDescriptorsGuided(*pair.query, *pair.match, Prior(Eigen::Isometry3d::Identity(), 0.5, 50.0), config);
  EXPECT_EQ(guided.nearest, exact.nearest);
  EXPECT_EQ(guided.correspondences->size(), exact.correspondences->size());
}

TEST(Match3dGuided, TheRightPriorKeepsTheRightCorrespondencesAndDropsWrongOnes) {
  const Pair& pair = MovedPair();
  const Match3dConfig config;
  const DescriptorMatches plain = MatchDescriptors(*pair.query, *pair.match, config, true);
  const DescriptorMatches guided = MatchDescriptorsGuided(*pair.query, *pair.match, Prior(pair.T_query_match, 0.02, 0.1), config);
  const int plain_right = Right(plain, pair), guided_right = Right(guided, pair);
  std::cout << "right correspondences: plain " << plain_right << " of " << plain.correspondences->size() << ", guided "
            << guided_right << " of " << guided.correspondences->size() << "\n";
  EXPECT_GE(guided_right, plain_right) << "a right match is inside the gate of the true pose";
  EXPECT_GT(guided_right, 20);
  EXPECT_LT(guided.correspondences->size() - guided_right, plain.correspondences->size() - plain_right)
      << "fewer wrong ones";
  for (const auto& c : *guided.correspondences) EXPECT_LE(c.distance, config.max_descriptor_dist2);
}

// 15° of yaw error moves keypoints 1–3 m out by 0.25–0.8 m: only the rotation part of the
// prior's covariance (J = R·[−[p]×, I]) opens the gate that far.
TEST(Match3dGuided, ARotatedPriorKeepsThemThroughTheRotationPartOfTheGate) {
  const Pair& pair = MovedPair();
  Match3dConfig config;
  config.hypothesis_sigma_m = 0.03;
  Eigen::Isometry3d rotated = pair.T_query_match;
  rotated.linear() = rotated.linear() * Eigen::AngleAxisd(15.0 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const int with_truth = Right(MatchDescriptorsGuided(*pair.query, *pair.match, Prior(pair.T_query_match, 0.2, 0.02), config), pair);
  const int with_rotated = Right(MatchDescriptorsGuided(*pair.query, *pair.match, Prior(rotated, 0.2, 0.02), config), pair);
  EXPECT_GE(with_rotated, 0.7 * with_truth) << with_rotated << " vs " << with_truth;
  EXPECT_GT(with_truth, 20);
}

TEST(Match3dGuided, AWrongConfidentPriorKeepsNoRightCorrespondence) {
  const Pair& pair = MovedPair();
  const Match3dConfig config;
  Eigen::Isometry3d wrong = pair.T_query_match;
  wrong.translation() += Eigen::Vector3d(1.5, -1.0, 0.0);
  const DescriptorMatches guided = MatchDescriptorsGuided(*pair.query, *pair.match, Prior(wrong, 0.01, 0.05), config);
  EXPECT_EQ(Right(guided, pair), 0);
  Match3dConfig on = config;
  on.guided = true;
  EXPECT_FALSE(Match3dMatcher(on).MatchFeatures(*pair.query, *pair.match, Prior(wrong, 0.01, 0.05)).result.accepted);
}

// Uncertain along x only, wrong by 0.8 m along y: the gate's bounding sphere holds the right
// keypoints, the Mahalanobis test under the prior's covariance does not.
TEST(Match3dGuided, AnAnisotropicGateIsNotASphere) {
  const Pair& pair = MovedPair();
  const Match3dConfig config;
  UncertainPose prior = Prior(pair.T_query_match, 0.005, 0.02);
  prior.cov(3, 3) = 1.0;  // σ 1 m along the match frame's x
  const int along_x = [&] {
    UncertainPose shifted = prior;
    shifted.T.translation() += pair.T_query_match.linear() * Eigen::Vector3d(0.8, 0, 0);
    return Right(MatchDescriptorsGuided(*pair.query, *pair.match, shifted, config), pair);
  }();
  UncertainPose across = prior;
  across.T.translation() += pair.T_query_match.linear() * Eigen::Vector3d(0, 0.8, 0);
  EXPECT_GT(along_x, 20) << "0.8 σ off along the uncertain axis: inside";
  EXPECT_EQ(Right(MatchDescriptorsGuided(*pair.query, *pair.match, across, config), pair), 0)
      << "~6 σ off across it: outside";
}

TEST(Match3dGuided, ANonFinitePriorGivesNoCorrespondences) {
  const Pair& pair = MovedPair();
  UncertainPose prior = Prior(pair.T_query_match, 0.02, 0.1);
  prior.cov(4, 4) = std::numeric_limits<double>::quiet_NaN();
  const DescriptorMatches m = MatchDescriptorsGuided(*pair.query, *pair.match, prior, Match3dConfig{});
  EXPECT_TRUE(m.correspondences->empty());
  EXPECT_EQ(m.nearest, std::vector<int>(pair.query->size(), -1));
}

TEST(Match3dGuided, TheMatcherClosesWithTheGuideOn) {
  const Pair& pair = MovedPair();
  Match3dConfig config;
  config.guided = true;
  const UncertainPose true_prior = Prior(pair.T_query_match, 0.02, 0.1);
  const size_t guided = MatchDescriptorsGuided(*pair.query, *pair.match, true_prior, config).correspondences->size();
  ASSERT_NE(guided, MatchDescriptors(*pair.query, *pair.match, config, false).correspondences->size());
  EXPECT_EQ(Match3dMatcher(config).MatchFeatures(*pair.query, *pair.match, true_prior).correspondences,
            static_cast<int>(guided))
      << "the matcher's correspondences are the guided ones";
  const Match3dResult r =
      Match3dMatcher(config).MatchFeatures(*pair.query, *pair.match, Prior(Eigen::Isometry3d::Identity(), 0.1, 0.3));
  ASSERT_TRUE(r.result.accepted) << r.result.reason << " (correspondences " << r.correspondences << ")";
  const Eigen::Isometry3d d = pair.T_query_match.inverse() * r.result.T_query_match;
  EXPECT_LT(d.translation().norm(), 0.05);
  EXPECT_LT(Eigen::AngleAxisd(d.rotation()).angle(), 1.0 * kDeg);
}

}  // namespace
}  // namespace regolith::slam
