// Issue 8, §IV-B steps 3–6: P3P-RANSAC + refinement on two rendered keyframes, the covariance,
// and the depth-coherence check against a planted wrong solution.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "slam/loop/matchkf/keyframe_pose.h"
#include "tests/slam/loop/matchkf/keyframe_scene.h"

namespace regolith::slam {
namespace {

using testing::BodyPose;

double AngleDeg(const Eigen::Isometry3d& T) { return Eigen::AngleAxisd(T.linear()).angle() * 180.0 / M_PI; }

struct RenderedPair {
  Keyframe k0, k1;
  Eigen::Isometry3d T_k1_k0_true;
  std::vector<Correspondence> pairs;
};

RenderedPair RenderPair() {
  const StereoCalibration calib = testing::MastCalibration(1.0);
  const auto ground = testing::GroundWithTexture(5);
  const Eigen::Isometry3d T_world_body0 = BodyPose(0.0, 0.0, 0.0), T_world_body1 = BodyPose(0.25, 0.2, 0.12);
  RenderedPair p;
  p.k0 = testing::PlaneKeyframe(ground, T_world_body0, calib, 0);
  p.k1 = testing::PlaneKeyframe(ground, T_world_body1, calib, 1);
  p.T_k1_k0_true = (T_world_body1 * calib.T_body_cam).inverse() * (T_world_body0 * calib.T_body_cam);
  KeyframeBowCache cache;
  cache.Configure(testing::PlaneVocabulary(calib), "plane", 1);
  Submap s;
  s.keyframes = {p.k0, p.k1};
  cache.AddSubmap(s);
  p.pairs = MatchKeyframeFeatures(p.k0, *cache.Get(0), p.k1, *cache.Get(1), 50, 0.75);
  return p;
}

const RenderedPair& Pair() {
  static const RenderedPair pair = RenderPair();
  return pair;
}

TEST(KeyframePose, P3pRansacAndRefinementRecoverTheRenderedRelativePose) {
  const RenderedPair& p = Pair();
  ASSERT_GE(p.pairs.size(), 50u) << "two overlapping views of a textured plane share many ORB matches";
  const KeyframePoseResult r = EstimateKeyframePose(p.pairs, p.k1.K, MatchKfConfig{});
  ASSERT_TRUE(r.accepted) << r.reason << " (" << r.matches << " matches, " << r.inliers << " inliers, "
                          << r.coherent << " coherent)";
  const Eigen::Isometry3d error = p.T_k1_k0_true.inverse() * r.T_k1_k0;
  EXPECT_LT(error.translation().norm(), 0.02) << "m";
  EXPECT_LT(AngleDeg(error), 0.5) << "deg";
  EXPECT_GE(r.inliers, 0.6 * r.matches);
}

TEST(KeyframePose, CovarianceIsPositiveDefiniteAndShrinksWithMorePoints) {
  const RenderedPair& p = Pair();
  const MatchKfConfig config;
  const PnpResult pnp = SolvePnpRansac(p.pairs, p.k1.K, config);
  ASSERT_TRUE(pnp.ok);
  const std::vector<int> all = DepthCoherent(p.pairs, pnp.inliers, pnp.T_k1_k0, config.depth_tolerance_m);
  ASSERT_GE(all.size(), 30u);
  const std::vector<int> quarter(all.begin(), all.begin() + static_cast<long>(all.size() / 4));
  const RefineResult full = RefinePose(p.pairs, all, p.k1.K, pnp.T_k1_k0, config);
  const RefineResult few = RefinePose(p.pairs, quarter, p.k1.K, pnp.T_k1_k0, config);
  ASSERT_TRUE(full.converged && few.converged) << full.why << " / " << few.why;
  for (const Matrix6d* cov : {&full.cov, &few.cov}) {
    EXPECT_TRUE(cov->isApprox(cov->transpose(), 1e-9));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(*cov).eigenvalues().minCoeff(), 0.0) << "positive definite";
  }
  // Four times the points: every direction at least as certain (Loewner order), and about
  // four times smaller overall.
  const Matrix6d difference = few.cov - full.cov;
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(difference).eigenvalues().minCoeff(), -1e-12);
  EXPECT_GT(few.cov.trace(), 2.0 * full.cov.trace());
}

// Points X₀ in k0; pixels of k1 that a wrong pose explains exactly, depths of k1 from the true one.
std::vector<Correspondence> PlantedPairs(const Eigen::Isometry3d& T_true, const Eigen::Isometry3d& T_pixels,
                                         const Eigen::Matrix3d& K) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> xy(-1.5, 1.5), z(2.0, 5.0);
  std::vector<Correspondence> pairs;
  for (int i = 0; i < 80; ++i) {
    Correspondence c;
    c.p_k0 = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
    const Eigen::Vector3d seen = T_pixels * c.p_k0;
    c.uv_k1 = (K * seen).hnormalized();
    c.p_k1 = T_true * c.p_k0;
    pairs.push_back(c);
  }
  return pairs;
}

TEST(KeyframePose, DepthCoherenceRejectsAPlantedWrongSolutionThatSatisfiesRansac) {
  Eigen::Matrix3d K;
  K << 580, 0, 343.5, 0, 580, 255.5, 0, 0, 1;
  Eigen::Isometry3d T_true = BodyPose(0.1, -0.05, 0.2);
  Eigen::Isometry3d T_wrong = T_true;
  T_wrong.translation() += Eigen::Vector3d(0.0, 0.0, 0.5);  // 0.5 m along the optical axis
  const MatchKfConfig config;
  const auto planted = PlantedPairs(T_true, T_wrong, K);
  const PnpResult pnp = SolvePnpRansac(planted, K, config);
  ASSERT_TRUE(pnp.ok);
  EXPECT_EQ(pnp.inliers.size(), planted.size()) << "the wrong pose explains every pixel";
  EXPECT_EQ(EstimateKeyframePose(planted, K, config).reason, "depth_coherence");
  // The same pixels with coherent depths pass.
  const KeyframePoseResult coherent = EstimateKeyframePose(PlantedPairs(T_true, T_true, K), K, config);
  EXPECT_TRUE(coherent.accepted) << coherent.reason;
  EXPECT_LT((coherent.T_k1_k0.translation() - T_true.translation()).norm(), 1e-6);
}

// Monte Carlo: the stereo points of k0 carry a depth error σ_z = c·z² along their ray (and their
// pixel σ across it), the pixels of k1 their own σ. Refined from the truth with the depth model,
// the covariance is honest: the NEES of the pose error over many draws averages 6 (6 dof).
// Taking the depths as exact (c = 0) on the same draws is over-confident.
struct NeesOfDraws {
  double with_depth_model = 0.0;
  double without = 0.0;
};

NeesOfDraws MeanNeesOverDraws(int draws) {
  Eigen::Matrix3d K;
  K << 290, 0, 171.5, 0, 290, 127.5, 0, 0, 1;
  const double baseline_m = 0.12, disparity_sigma_px = 0.25;
  const double c = disparity_sigma_px / (K(0, 0) * baseline_m);  // σ_z = c·z²
  MatchKfConfig config;
  // Least squares, to test the noise model alone: the default Cauchy scale 1 also counts the
  // robust loss's down-weighting in the covariance, which makes it conservative (NEES ~4 here).
  config.cauchy_scale = 1000.0;
  const Eigen::Isometry3d T_true = BodyPose(0.3, -0.1, 0.25);  // k0 → k1: 0.3 m aside, turned 14°
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0), depth(1.0, 5.0);
  NeesOfDraws mean;
  for (int d = 0; d < draws; ++d) {
    std::vector<Correspondence> pairs;
    for (int i = 0; i < 60; ++i) {
      const double z = depth(rng);
      const Eigen::Vector3d X_true(0.6 * z * u(rng), 0.4 * z * u(rng), z);
      Correspondence cp;
      const double sigma_lateral = config.pixel_sigma_px * z / K(0, 0);
      cp.p_k0 = X_true + (X_true / z) * (c * z * z * n01(rng)) +
                Eigen::Vector3d(sigma_lateral * n01(rng), sigma_lateral * n01(rng), 0.0);
      cp.uv_k1 = (K * (T_true * X_true)).hnormalized() +
                 config.pixel_sigma_px * Eigen::Vector2d(n01(rng), n01(rng));
      cp.p_k1 = T_true * X_true;
      pairs.push_back(cp);
    }
    std::vector<int> all(pairs.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    for (const bool model : {true, false}) {
      const RefineResult r = RefinePose(pairs, all, K, T_true, config, model ? c : 0.0);
      EXPECT_TRUE(r.converged) << r.why;
      const Vector6d e = Ominus(T_true, r.T_k1_k0);  // truth in the estimate's right perturbation
      (model ? mean.with_depth_model : mean.without) += e.dot(r.cov.ldlt().solve(e)) / draws;
    }
  }
  return mean;
}

TEST(KeyframePose, CovarianceWithTheStereoDepthErrorIsHonest) {
  const NeesOfDraws nees = MeanNeesOverDraws(300);
  std::cout << "mean NEES with the depth model " << nees.with_depth_model << ", with exact depths " << nees.without << "\n";
  EXPECT_GT(nees.with_depth_model, 4.8) << "mean NEES of 300 draws, 6 expected";
  EXPECT_LT(nees.with_depth_model, 7.5) << "mean NEES of 300 draws, 6 expected";
  EXPECT_GT(nees.without, 1.5 * nees.with_depth_model) << "exact depths understate the uncertainty";
}

TEST(KeyframePose, TooFewMatchesAndTooFewInliersAreNamed) {
  const RenderedPair& p = Pair();
  const std::vector<Correspondence> three(p.pairs.begin(), p.pairs.begin() + 3);
  EXPECT_EQ(EstimateKeyframePose(three, p.k1.K, MatchKfConfig{}).reason, "too_few_matches");
  std::vector<Correspondence> scrambled = p.pairs;  // pixels of k1 shuffled: no consistent pose
  std::mt19937_64 rng(5);
  for (size_t i = scrambled.size() - 1; i > 0; --i) std::swap(scrambled[i].uv_k1, scrambled[rng() % (i + 1)].uv_k1);
  EXPECT_EQ(EstimateKeyframePose(scrambled, p.k1.K, MatchKfConfig{}).reason, "pnp_inliers");
}

}  // namespace
}  // namespace regolith::slam
