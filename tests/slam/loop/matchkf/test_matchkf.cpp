// Issue 8, the keyframe matcher end to end on rendered keyframes: the induced submap transform,
// the roll/pitch check, the BoW cache computed once and shared, per-instance thresholds.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "slam/common/se3.h"

#include "slam/loop/bow/vocabulary_io.h"
#include "slam/loop/matchkf/matchkf.h"
#include "tests/slam/loop/matchkf/keyframe_scene.h"

namespace regolith::slam {
namespace {

using testing::BodyPose;

struct TwoSubmaps {
  Submap older, newer;
  Eigen::Isometry3d T_newer_older_true;
};

// The older submap drives along x over texture 5; the newer one starts with a keyframe of an
// unrelated place (random descriptors), then drives 5–10 cm beside the older keyframes.
TwoSubmaps MakeSubmaps(double newer_roll_rad, double newer_pitch_rad = 0.0) {
  const StereoCalibration calib = testing::MastCalibration(1.0);
  const auto ground = testing::GroundWithTexture(5), elsewhere = testing::GroundWithTexture(21);
  TwoSubmaps s;
  const Eigen::Isometry3d T_world_s0 = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d T_world_s1 = BodyPose(0.3, 0.0, 0.1, newer_roll_rad, newer_pitch_rad);
  s.older.id = 0;
  s.newer.id = 1;
  for (int i = 0; i < 3; ++i)
    s.older.keyframes.push_back(testing::PlaneKeyframe(ground, BodyPose(0.5 * i, 0.0, 0.0), calib, i, T_world_s0));
  s.newer.keyframes.push_back(testing::PlaneKeyframe(elsewhere, BodyPose(3.0, 2.0, 1.0), calib, 3, T_world_s1));
  // Noise textures all look alike to a vocabulary; "elsewhere" gets descriptors of another world.
  cv::randu(s.newer.keyframes.back().descriptors, 0, 256);
  for (int i = 1; i < 3; ++i)
    s.newer.keyframes.push_back(
        testing::PlaneKeyframe(ground, BodyPose(0.5 * i + 0.05, 0.1, 0.05), calib, 3 + i, T_world_s1));
  s.T_newer_older_true = T_world_s1.inverse() * T_world_s0;
  return s;
}

std::shared_ptr<KeyframeBowCache> PlaneCache() {
  auto cache = std::make_shared<KeyframeBowCache>();
  cache->Configure(testing::PlaneVocabulary(testing::MastCalibration(1.0)), "plane", MatchKfConfig{}.direct_index_level);
  return cache;
}

MatchResult RunMatch(const TwoSubmaps& s, KfMatcher* matcher) {
  matcher->OnSubmapClosed(s.older);
  matcher->OnSubmapClosed(s.newer);
  return matcher->Match(s.newer, s.older, UncertainPose{});
}

TEST(KfMatcher, RecoversTheInducedSubmapTransformWithAPositiveDefiniteCovariance) {
  const TwoSubmaps s = MakeSubmaps(0.0);
  KfMatcher matcher(MatchKfConfig{}, PlaneCache());
  const MatchResult r = RunMatch(s, &matcher);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_EQ(r.modality, "kf");
  const Eigen::Isometry3d error = s.T_newer_older_true.inverse() * r.T_query_match;
  EXPECT_LT(error.translation().norm(), 0.02) << "m";
  EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle(), 0.5 * M_PI / 180.0) << "rad";
  EXPECT_EQ(r.cov.llt().info(), Eigen::Success) << "positive definite";
  EXPECT_TRUE(IsCovariance(r.cov));
  EXPECT_EQ(matcher.global_threshold().count(), 3) << "one evaluation per keyframe of the newer submap";
}

// The evidence behind an accepted constraint (what `regolith run` draws as match images): the
// query keyframe of the newer submap, the match keyframe of the older one, and inlier pairs
// (query feature, match feature) that agree with the accepted pose: the match feature's 3D
// point, moved into the query keyframe by T_k1_k0 = T_s1_k1⁻¹ · T_s1_s0 · T_s0_k0, lands on
// the query feature.
TEST(KfMatcher, EvidenceNamesBothKeyframesAndInliersThatReproject) {
  const TwoSubmaps s = MakeSubmaps(0.0);
  KfMatcher matcher(MatchKfConfig{}, PlaneCache());
  const MatchResult r = RunMatch(s, &matcher);
  ASSERT_TRUE(r.accepted) << r.reason;
  auto find = [](const Submap& submap, int id) -> const Keyframe* {
    for (const auto& kf : submap.keyframes)
      if (kf.id == id) return &kf;
    return nullptr;
  };
  const Keyframe* k1 = find(s.newer, r.evidence.query_keyframe_id);
  const Keyframe* k0 = find(s.older, r.evidence.match_keyframe_id);
  ASSERT_NE(k1, nullptr) << "query keyframe " << r.evidence.query_keyframe_id << " is not in the newer submap";
  ASSERT_NE(k0, nullptr) << "match keyframe " << r.evidence.match_keyframe_id << " is not in the older submap";
  ASSERT_GE(r.evidence.features.size(), 4u);
  const Eigen::Isometry3d T_k1_k0 = k1->T_submap_kf.inverse() * r.T_query_match * k0->T_submap_kf;
  int close = 0;
  for (const auto& [i1, i0] : r.evidence.features) {
    ASSERT_GE(i1, 0);
    ASSERT_LT(i1, static_cast<int>(k1->keypoints.size()));
    ASSERT_GE(i0, 0);
    ASSERT_LT(i0, static_cast<int>(k0->keypoints.size()));
    ASSERT_TRUE(k0->p_cam[static_cast<size_t>(i0)].has_value()) << "an inlier has depth in the match keyframe";
    const Eigen::Vector3d uvw = k1->K * (T_k1_k0 * *k0->p_cam[static_cast<size_t>(i0)]);
    const Eigen::Vector2d uv = uvw.head<2>() / uvw.z();
    const cv::Point2f& pt = k1->keypoints[static_cast<size_t>(i1)].pt;
    close += (uv - Eigen::Vector2d(pt.x, pt.y)).norm() < 3.0 ? 1 : 0;
  }
  EXPECT_GE(close, 0.9 * r.evidence.features.size()) << "inliers must reproject under the accepted pose";
}

TEST(KfMatcher, RejectsATiltedInducedTransformAsRollPitch) {
  const TwoSubmaps tilted = MakeSubmaps(5.0 * M_PI / 180.0);  // the newer "submap frame" is rolled 5°
  KfMatcher matcher(MatchKfConfig{}, PlaneCache());
  EXPECT_EQ(RunMatch(tilted, &matcher).reason, "roll_pitch");
  MatchKfConfig loose;
  loose.max_roll_pitch_rad = 10.0 * M_PI / 180.0;
  KfMatcher tolerant(loose, PlaneCache());
  EXPECT_TRUE(RunMatch(tilted, &tolerant).accepted) << "the threshold is the config's";
}

TEST(KfMatcher, BowVectorsAreComputedOnceAndSharedWhileThresholdsStayPerInstance) {
  const TwoSubmaps s = MakeSubmaps(0.0);
  const auto cache = PlaneCache();
  KfMatcher a(MatchKfConfig{}, cache), b(MatchKfConfig{}, cache);
  for (KfMatcher* m : {&a, &b}) {
    m->OnSubmapClosed(s.older);
    m->OnSubmapClosed(s.newer);
  }
  EXPECT_EQ(cache->transforms(), 6) << "six keyframes, transformed once each";
  EXPECT_TRUE(a.Match(s.newer, s.older, UncertainPose{}).accepted);
  EXPECT_EQ(a.global_threshold().count(), 3);
  EXPECT_EQ(b.global_threshold().count(), 0) << "s_min/s_max belong to one matcher";
  EXPECT_EQ(cache->transforms(), 6) << "matching transforms nothing";
}

TEST(KfMatcher, TheFirstEvaluationAloneFailsTheGlobalThreshold) {
  TwoSubmaps s = MakeSubmaps(0.0);
  s.newer.keyframes.erase(s.newer.keyframes.begin());  // keep only keyframes that match
  s.newer.keyframes.resize(1);
  KfMatcher matcher(MatchKfConfig{}, PlaneCache());
  const MatchResult r = RunMatch(s, &matcher);
  EXPECT_EQ(r.reason, "bow_global_threshold");
  EXPECT_EQ(r.details, "keyframes=1/3 selected=0 verified=0");
}

// The number after `key=` in a MatchResult::details text (NaN when the key is absent).
double DetailValue(const std::string& details, const std::string& key) {
  const size_t at = details.find(" " + key + "=");
  return at == std::string::npos ? std::nan("") : std::stod(details.substr(at + key.size() + 2));
}

// constraints.csv's `details` column for kf: the keyframe counts, how many pairs the BoW steps
// let through and were verified, and the figures of the pair that was accepted (or went furthest).
TEST(KfMatcher, DetailsNameTheVerifiedPairAndItsCounts) {
  const TwoSubmaps s = MakeSubmaps(0.0);
  KfMatcher matcher(MatchKfConfig{}, PlaneCache());
  const MatchResult r = RunMatch(s, &matcher);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_EQ(r.details.rfind("keyframes=3/3 selected=", 0), 0u) << r.details;
  const std::string pair =
      " pair=" + std::to_string(r.evidence.query_keyframe_id) + "/" + std::to_string(r.evidence.match_keyframe_id) + " ";
  EXPECT_NE(r.details.find(pair), std::string::npos) << r.details;
  EXPECT_GE(DetailValue(r.details, "verified"), 1.0) << r.details;
  EXPECT_LE(DetailValue(r.details, "verified"), DetailValue(r.details, "selected")) << r.details;
  EXPECT_GE(DetailValue(r.details, "coherent"), static_cast<double>(r.evidence.features.size())) << r.details;
  EXPECT_LE(DetailValue(r.details, "coherent"), DetailValue(r.details, "inliers")) << r.details;
  EXPECT_LE(DetailValue(r.details, "inliers"), DetailValue(r.details, "matches")) << r.details;
  EXPECT_NEAR(DetailValue(r.details, "roll_deg"), 0.0, 0.5) << r.details;

  const TwoSubmaps tilted = MakeSubmaps(5.0 * M_PI / 180.0);
  KfMatcher strict(MatchKfConfig{}, PlaneCache());
  const MatchResult t = RunMatch(tilted, &strict);
  ASSERT_EQ(t.reason, "roll_pitch");
  EXPECT_NEAR(std::abs(DetailValue(t.details, "roll_deg")), 5.0, 0.5) << "the rejected pair's roll: " << t.details;
}

TEST(KfMatcher, ConfigAndVocabularyErrorsAreNamed) {
  MatchKfConfig even;
  even.window_keyframes = 4;
  std::string why;
  EXPECT_FALSE(even.IsValid(&why));
  EXPECT_NE(why.find("window_keyframes"), std::string::npos) << why;
  MatchKfConfig missing;
  missing.vocabulary_file = "/nonexistent/vocab.bin";
  try {
    MakeKfMatcher(missing, nullptr);
    ADD_FAILURE() << "a missing vocabulary must throw";
  } catch (const bow::VocabularyError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/vocab.bin"), std::string::npos) << e.what();
  }
}

// Issue 35: a pitch-only tilt is rejected too (a check that tested roll twice let it through),
// and the details name the pitch, not the roll.
TEST(KfMatcher, RejectsAPitchOnlyTiltAsRollPitch) {
  const TwoSubmaps tilted = MakeSubmaps(0.0, 5.0 * M_PI / 180.0);  // the newer "submap frame" pitched 5°
  KfMatcher matcher(MatchKfConfig{}, PlaneCache());
  const MatchResult r = RunMatch(tilted, &matcher);
  ASSERT_EQ(r.reason, "roll_pitch") << "a 5° pitch exceeds max_roll_pitch_rad; " << r.details;
  EXPECT_NEAR(std::abs(DetailValue(r.details, "pitch_deg")), 5.0, 0.5) << r.details;
  EXPECT_NEAR(DetailValue(r.details, "roll_deg"), 0.0, 0.5) << r.details;
  MatchKfConfig loose;
  loose.max_roll_pitch_rad = 10.0 * M_PI / 180.0;
  KfMatcher tolerant(loose, PlaneCache());
  EXPECT_TRUE(RunMatch(tilted, &tolerant).accepted) << "within the config's threshold";
}

// Issue 35: the constraint's covariance is the composed one. With the keyframe-in-submap
// covariances Σ_1 (of T_s1_k1) and Σ_0 (of T_s0_k0) far larger than the PnP one, the
// constraint's covariance minus that of the same match with exact keyframe poses must be
// J_1·Σ_1·J_1ᵀ + J_0·Σ_0·J_0ᵀ, the Jacobians of T_s1_k1·Exp(ξ_1)·T_k1_k0·(T_s0_k0·Exp(ξ_0))⁻¹
// taken here by central differences, independently of se3.cpp.
Matrix6d Correlated(double sigma, double correlation, int shift) {
  Matrix6d A = Matrix6d::Identity() * sigma;
  for (int i = 0; i < 6; ++i) A(i, (i + shift) % 6) += correlation * sigma;
  return A * A.transpose();
}

TEST(KfMatcher, ConstraintCovarianceIsTheFirstOrderPropagationThroughAllThreeFactors) {
  const TwoSubmaps exact = MakeSubmaps(0.0);
  KfMatcher m0(MatchKfConfig{}, PlaneCache());
  const MatchResult r0 = RunMatch(exact, &m0);
  ASSERT_TRUE(r0.accepted) << r0.reason;
  TwoSubmaps uncertain = exact;
  for (auto& kf : uncertain.newer.keyframes) kf.cov_submap_kf = Correlated(0.02, 0.5, 1);
  for (auto& kf : uncertain.older.keyframes) kf.cov_submap_kf = Correlated(0.03, -0.4, 2);
  KfMatcher m1(MatchKfConfig{}, PlaneCache());
  const MatchResult r1 = RunMatch(uncertain, &m1);
  ASSERT_TRUE(r1.accepted) << r1.reason;
  ASSERT_EQ(r1.evidence.query_keyframe_id, r0.evidence.query_keyframe_id) << "the same pair is verified";
  ASSERT_EQ(r1.evidence.match_keyframe_id, r0.evidence.match_keyframe_id) << "the same pair is verified";
  const Keyframe* k1 = nullptr;
  const Keyframe* k0 = nullptr;
  for (const auto& kf : uncertain.newer.keyframes) k1 = kf.id == r1.evidence.query_keyframe_id ? &kf : k1;
  for (const auto& kf : uncertain.older.keyframes) k0 = kf.id == r1.evidence.match_keyframe_id ? &kf : k0;
  ASSERT_TRUE(k1 && k0);
  const Eigen::Isometry3d T_k1_k0 = k1->T_submap_kf.inverse() * r1.T_query_match * k0->T_submap_kf;
  const auto induced = [&](const Vector6d& xi1, const Vector6d& xi0) {
    return Oplus(k1->T_submap_kf, xi1) * T_k1_k0 * Oplus(k0->T_submap_kf, xi0).inverse();
  };
  const Eigen::Isometry3d mean = induced(Vector6d::Zero(), Vector6d::Zero());
  Matrix6d J1, J0;
  const double eps = 1e-6;
  for (int k = 0; k < 6; ++k) {
    const Vector6d e = Vector6d::Unit(k) * eps;
    J1.col(k) = (Ominus(induced(e, Vector6d::Zero()), mean) - Ominus(induced(-e, Vector6d::Zero()), mean)) / (2 * eps);
    J0.col(k) = (Ominus(induced(Vector6d::Zero(), e), mean) - Ominus(induced(Vector6d::Zero(), -e), mean)) / (2 * eps);
  }
  const Matrix6d from_keyframes = J1 * k1->cov_submap_kf * J1.transpose() + J0 * k0->cov_submap_kf * J0.transpose();
  ASSERT_GT(from_keyframes.norm(), 100.0 * r0.cov.norm()) << "the keyframe terms dominate the PnP one";
  const Matrix6d added = r1.cov - r0.cov;
  EXPECT_LT((added - from_keyframes).norm(), 0.01 * from_keyframes.norm())
      << "constraint covariance minus the exact-keyframe one:\n" << added << "\nfirst-order propagation:\n"
      << from_keyframes;
}

// Step 8's gate: a constraint whose own worst 1σ exceeds max_sigma_rotation_deg or
// max_sigma_position_m is rejected as uncertain, whichever of the two it exceeds.
TEST(KfMatcher, RejectsAConstraintWhoseOwnUncertaintyExceedsTheGateAsUncertain) {
  const TwoSubmaps exact = MakeSubmaps(0.0);
  const auto with_keyframe_sigma = [&](double rotation_rad, double position_m) {
    TwoSubmaps s = exact;
    Matrix6d cov = Matrix6d::Zero();
    cov.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * rotation_rad * rotation_rad;
    cov.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * position_m * position_m;
    for (auto& kf : s.newer.keyframes) kf.cov_submap_kf = cov;
    return s;
  };
  const double deg = M_PI / 180.0;
  const struct {
    double rotation_rad, position_m;
    const char* reason;
  } cases[] = {{0.5 * deg, 0.01, ""}, {5.0 * deg, 0.01, "uncertain"}, {0.5 * deg, 0.5, "uncertain"}};
  for (const auto& c : cases) {
    KfMatcher matcher(MatchKfConfig{}, PlaneCache());
    const MatchResult r = RunMatch(with_keyframe_sigma(c.rotation_rad, c.position_m), &matcher);
    EXPECT_EQ(r.reason, c.reason) << "keyframe σ " << c.rotation_rad / deg << "°, " << c.position_m << " m: " << r.details;
    EXPECT_NE(r.details.find(" sigma_rot_deg="), std::string::npos) << r.details;
  }
  MatchKfConfig loose;
  loose.max_sigma_rotation_rad = 10.0 * deg;
  loose.max_sigma_position_m = 1.0;
  KfMatcher tolerant(loose, PlaneCache());
  const MatchResult r = RunMatch(with_keyframe_sigma(5.0 * deg, 0.5), &tolerant);
  EXPECT_TRUE(r.accepted) << "the bounds are the config's: " << r.reason << " " << r.details;
  EXPECT_GT(WorstSigma(r.cov.topLeftCorner<3, 3>()), 4.9 * deg) << "the keyframe's σ is in the constraint's";
  EXPECT_GT(WorstSigma(r.cov.bottomRightCorner<3, 3>()), 0.49);
}

// Step 6's depth model reaches the constraint: the keyframes' disparity σ widens the covariance
// (with exact keyframe poses, all of it is the keyframe pair's).
TEST(KfMatcher, TheKeyframesDisparitySigmaWidensTheConstraintsCovariance) {
  const TwoSubmaps s = MakeSubmaps(0.0);
  MatchKfConfig exact_depths;
  exact_depths.disparity_sigma_px = 0.0;
  KfMatcher with_model(MatchKfConfig{}, PlaneCache()), without(exact_depths, PlaneCache());
  const MatchResult r1 = RunMatch(s, &with_model), r0 = RunMatch(s, &without);
  ASSERT_TRUE(r1.accepted && r0.accepted) << r1.reason << " / " << r0.reason;
  ASSERT_EQ(r1.evidence.query_keyframe_id, r0.evidence.query_keyframe_id) << "the same pair is verified";
  EXPECT_GT(r1.cov.trace(), 1.05 * r0.cov.trace()) << "with σ_d " << MatchKfConfig{}.disparity_sigma_px << " px";
}

}  // namespace
}  // namespace regolith::slam
