// CandidateQueue on a synthetic out-and-back traverse: the return pass revisits the outbound
// submaps 1 m to the side; submaps far apart never overlapped.
#include "slam/loop/candidates.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>
#include <set>
#include <utility>

namespace regolith::slam {
namespace {

constexpr int kPerPass = 6;         // submaps per pass
constexpr double kSubmapLen = 5.0;  // path length per submap [m]
constexpr double kHalfWidth = 2.0;  // observed ground strip ±2 m around the path [m]
constexpr double kCell = 0.2;       // footprint voxel [m]
const Eigen::Isometry3d kIdentity = Eigen::Isometry3d::Identity();

// Submap k < 6: outbound along +x at y = 0; k ≥ 6: back along −x at y = 1 m.
Eigen::Isometry3d TrueSubmapPose(int k) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (k < kPerPass) {
    T.translation() = Eigen::Vector3d(kSubmapLen * k, 0.0, 0.0);
  } else {
    T.translation() = Eigen::Vector3d(kSubmapLen * (2 * kPerPass - k), 1.0, 0.0);
    T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  return T;
}

// The ground the submap saw: a flat strip along its 5 m of path, in the submap frame.
std::vector<Eigen::Vector3f> StripPoints() {
  std::vector<Eigen::Vector3f> pts;
  for (double x = 0.0; x < kSubmapLen; x += 0.05)
    for (double y = -kHalfWidth; y <= kHalfWidth; y += 0.05) pts.emplace_back(x, y, -1.0f);
  return pts;
}

SubmapFootprint Footprint(int k, const Eigen::Isometry3d& T_world_submap) {
  return MakeFootprint(k, T_world_submap, StripPoints(), kCell);
}

Matrix6d TranslationCovariance(double sigma_m) {
  Matrix6d cov = Matrix6d::Zero();
  cov.bottomRightCorner<3, 3>() = sigma_m * sigma_m * Matrix3d::Identity();
  return cov;
}

std::vector<Candidate> DrainQueue(CandidateQueue* queue) {
  std::vector<Candidate> out;
  while (auto c = queue->Pop()) out.push_back(*c);
  return out;
}

TEST(CandidateQueue, QueuesRevisitsBestFirstAndNeverDisjointOrAdjacentPairs) {
  CandidateQueue queue;
  for (int k = 0; k < 2 * kPerPass; ++k) queue.AddSubmap(Footprint(k, TrueSubmapPose(k)), {});
  const std::vector<Candidate> popped = DrainQueue(&queue);
  std::set<std::pair<int64_t, int64_t>> pairs;
  for (size_t i = 0; i < popped.size(); ++i) {
    const Candidate& c = popped[i];
    pairs.insert({c.query_id, c.match_id});
    EXPECT_GE(c.query_id - c.match_id, 2) << "neighbours in time are skipped";
    if (i > 0) {
      EXPECT_LE(c.score, popped[i - 1].score) << "best first";
    }
    // Ground truth: the strips are 4 m wide and 1 m apart, so a revisit covers ≥ 3/4 of the
    // cells; anything queued must really share ground.
    const Eigen::Isometry3d T = TrueSubmapPose(c.query_id).inverse() * TrueSubmapPose(c.match_id);
    EXPECT_GT(OverlapFraction(Footprint(c.query_id, kIdentity).cells_submap, Footprint(c.match_id, kIdentity).cells_submap,
                              T, 0.5 * kCell),
              0.1)
        << "queued a pair without real overlap: " << c.query_id << "-" << c.match_id;
  }
  for (int j = 1; j < kPerPass; ++j) {
    const int back = kPerPass + j, out = kPerPass - 1 - j;
    EXPECT_TRUE(pairs.count({back, out})) << "revisit " << back << "-" << out << " not queued";
  }
  EXPECT_FALSE(pairs.count({11, 5})) << "20 m apart, never overlapped";
  EXPECT_FALSE(pairs.count({2, 0})) << "consecutive outbound submaps do not overlap";
  EXPECT_TRUE(queue.empty());
}

TEST(CandidateQueue, UncertaintyInflationRecoversADriftedRevisit) {
  // The return pass is estimated 3 m off to the side (drift): its strip no longer overlaps the
  // outbound strip at the base radius, but a 1.5 m relative σ inflates the radius by 3 m.
  Eigen::Isometry3d drift = Eigen::Isometry3d::Identity();
  drift.translation() = Eigen::Vector3d(0.0, 3.0, 0.0);
  for (double sigma : {0.0, 1.5}) {
    CandidateQueue queue;
    const int back = 10, out = 1;  // a true revisit pair
    queue.AddSubmap(Footprint(out, TrueSubmapPose(out)), {});
    const std::map<int64_t, Matrix6d> cov{{out, TranslationCovariance(sigma)}};
    const std::vector<Candidate> scored = queue.AddSubmap(Footprint(back, drift * TrueSubmapPose(back)), cov);
    ASSERT_EQ(scored.size(), 1u);
    EXPECT_NEAR(scored[0].radius_m, queue.config().match_radius_m + 2.0 * sigma, 1e-9);
    if (sigma == 0.0) {
      EXPECT_LT(scored[0].score, queue.config().min_score) << "score " << scored[0].score;
      EXPECT_TRUE(queue.empty());
    } else {
      EXPECT_GT(scored[0].score, 0.7) << "score " << scored[0].score;
      ASSERT_EQ(queue.size(), 1u);
      EXPECT_EQ(queue.Pop()->match_id, out);
    }
  }
}

TEST(CandidateQueue, RotationUncertaintyInflatesByTheLeverArm) {
  CandidateQueue queue;
  queue.AddSubmap(Footprint(0, TrueSubmapPose(0)), {});
  Matrix6d cov = Matrix6d::Zero();
  cov(2, 2) = 0.1 * 0.1;  // 0.1 rad yaw σ
  const SubmapFootprint query = Footprint(3, TrueSubmapPose(3));
  const std::vector<Candidate> scored = queue.AddSubmap(query, {{0, cov}});
  ASSERT_EQ(scored.size(), 1u);
  const double R = Footprint(0, kIdentity).radius_m;
  EXPECT_NEAR(scored[0].radius_m, queue.config().match_radius_m + 2.0 * 0.1 * R, 1e-6);
}

std::vector<Eigen::Vector3f> Patch(double x0, double x1, double y0, double y1) {
  std::vector<Eigen::Vector3f> pts;
  for (double x = x0; x <= x1; x += 0.05)
    for (double y = y0; y <= y1; y += 0.05) pts.emplace_back(x, y, -1.0f);
  return pts;
}

// Monte-Carlo coverage on two unequal submaps (a 10 m match strip, a 2 m query patch) with the
// yaw–lateral cross-covariance odometry produces (ρ_y = 10 m·φ_z): for the farthest match cell
// the displacement along its worst direction stays within the inflation k·σ in at least
// P(|N(0,1)| ≤ k) of the samples, and its norm, for every cell, in at least P(χ²₃ ≤ k²).
// σ² = λρ + R²λφ covers only 84 % here (under by √2), and the query's radius 2.2 m only 78 %.
TEST(CandidateQueue, InflationCoversTheSampledDisplacementOfTheFarthestCell) {
  CandidateConfig config;
  config.max_inflation_m = 10.0;  // no cap in this test
  CandidateQueue queue(config);
  const SubmapFootprint match = MakeFootprint(0, kIdentity, Patch(0.0, 10.0, -1.0, 1.0), kCell);
  Eigen::Isometry3d T_world_query = Eigen::Isometry3d::Identity();
  T_world_query.translation() = Eigen::Vector3d(8.0, 0.5, 0.0);
  T_world_query.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const SubmapFootprint query = MakeFootprint(5, T_world_query, Patch(0.0, 2.0, -0.5, 0.5), kCell);
  ASSERT_GT(match.radius_m, 3.0 * query.radius_m);
  Matrix6d cov = Matrix6d::Zero();  // ξ = [φ; ρ] of T_query_match, yaw and lateral correlated
  Eigen::Matrix<double, 6, 6> L = Eigen::Matrix<double, 6, 6>::Zero();
  L(2, 2) = 0.02;       // φ_z
  L(4, 2) = 10.0 * 0.02;  // ρ_y = 10 m · φ_z
  for (int i : {0, 1}) L(i, i) = 0.001;
  for (int i : {3, 4, 5}) L(i, i) = 0.01;
  cov = L * L.transpose();
  queue.AddSubmap(match, {});
  const std::vector<Candidate> scored = queue.AddSubmap(query, {{0, cov}});
  ASSERT_EQ(scored.size(), 1u);
  const double inflation = scored[0].radius_m - config.match_radius_m;
  EXPECT_NEAR(inflation, config.sigma_scale * CellDisplacementSigma(cov, match.radius_m), 1e-9);
  const Eigen::Isometry3d T = scored[0].T_query_match.T;
  std::vector<Eigen::Vector3d> cells;  // the farthest first, then every 7th
  size_t far = 0;
  for (size_t i = 0; i < match.cells_submap.size(); ++i)
    if (match.cells_submap[i].norm() > match.cells_submap[far].norm()) far = i;
  cells.push_back(match.cells_submap[far].cast<double>());
  for (size_t i = 0; i < match.cells_submap.size(); i += 7) cells.push_back(match.cells_submap[i].cast<double>());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  const int samples = 20000;
  std::vector<Eigen::Vector3d> far_delta;
  std::vector<int> norm_inside(cells.size(), 0);
  for (int s = 0; s < samples; ++s) {
    Vector6d z;
    for (int i = 0; i < 6; ++i) z[i] = n01(rng);
    const Eigen::Isometry3d T_true = T * ExpSE3(L * z);
    for (size_t c = 0; c < cells.size(); ++c) {
      const Eigen::Vector3d delta = T_true * cells[c] - T * cells[c];
      norm_inside[c] += delta.norm() <= inflation;
      if (c == 0) far_delta.push_back(delta);
    }
  }
  Matrix3d scatter = Matrix3d::Zero();
  for (const auto& d : far_delta) scatter += d * d.transpose();
  const Eigen::Vector3d u = Eigen::SelfAdjointEigenSolver<Matrix3d>(scatter).eigenvectors().col(2);
  int along_inside = 0;
  for (const auto& d : far_delta) along_inside += std::abs(u.dot(d)) <= inflation;
  const double along = double(along_inside) / samples;  // sd of the fraction 0.0015
  RecordProperty("coverage_worst_direction_farthest_cell", std::to_string(along));
  EXPECT_GE(along, 0.954 - 0.005) << "inflation " << inflation << " m, farthest cell " << cells[0].transpose();
  for (size_t c = 0; c < cells.size(); ++c)
    EXPECT_GE(double(norm_inside[c]) / samples, 0.739 - 0.01) << "cell " << cells[c].transpose();
}

// Every submap's grid is built once in its own frame and reused at every inflation: the score
// equals the brute-force overlap for radii on several bucket levels.
TEST(CandidateQueue, ScoreEqualsBruteForceOverlapAtEveryInflation) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f);
  std::vector<Eigen::Vector3f> pa, pb;
  for (int i = 0; i < 400; ++i) pa.emplace_back(u(rng), u(rng), 0.3f * u(rng));
  for (int i = 0; i < 300; ++i) pb.emplace_back(u(rng), u(rng), 0.3f * u(rng));
  Eigen::Isometry3d T_world_b = Eigen::Isometry3d::Identity();
  T_world_b.translation() = Eigen::Vector3d(1.5, -0.7, 0.1);
  T_world_b.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto brute = [](const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b,
                  const Eigen::Isometry3d& T_a_b, double r) {
    int hits = 0;
    for (const auto& p : a) {
      bool hit = false;
      for (const auto& q : b) hit = hit || ((T_a_b.cast<float>() * q) - p).norm() <= r;
      hits += hit;
    }
    return double(hits) / a.size();
  };
  CandidateQueue queue;
  const SubmapFootprint a = MakeFootprint(0, kIdentity, pa, 0.1);
  queue.AddSubmap(a, {});
  for (int k = 0; k < 6; ++k) {
    const double sigma = 0.05 + 0.23 * k;  // radius 0.4 … 2.75 m: bucket levels 0 … 4
    const SubmapFootprint b = MakeFootprint(2 + 2 * k, T_world_b, pb, 0.1);
    const std::vector<Candidate> scored = queue.AddSubmap(b, {{0, TranslationCovariance(sigma)}});
    const Candidate& c = scored.front();
    ASSERT_EQ(c.match_id, 0);
    const double expected = std::max(brute(b.cells_submap, a.cells_submap, c.T_query_match.T, c.radius_m),
                                     brute(a.cells_submap, b.cells_submap, c.T_query_match.T.inverse(), c.radius_m));
    EXPECT_DOUBLE_EQ(c.score, expected) << "radius " << c.radius_m;
  }
}

TEST(CandidateQueue, PossibleMatchesAreNearbyOlderNonAdjacentSubmaps) {
  CandidateQueue queue;
  for (int k = 0; k < 2 * kPerPass - 1; ++k) queue.AddSubmap(Footprint(k, TrueSubmapPose(k)), {});
  const std::vector<int64_t> ids = queue.PossibleMatches(Footprint(11, TrueSubmapPose(11)));
  // Submap 11 has its origin at (5, 1) and a radius ≈ 5.4 m like every strip; with the reach
  // r₀ + r_max = 3.3 m, origins within ≈ 14.1 m qualify: outbound 0–3 (x = 0, 5, 10, 15) and
  // return 9 (x = 15); 4 and 8 (x = 20) are 15 m away and 10 is adjacent in time.
  EXPECT_EQ(ids, (std::vector<int64_t>{0, 1, 2, 3, 9}));
}

TEST(CandidateQueue, FootprintVoxelizesAndBoundsRadius) {
  const std::vector<Eigen::Vector3f> pts{{0.01f, 0.01f, 0.01f}, {0.02f, 0.03f, 0.04f}, {1.05f, 0.0f, 0.0f}};
  const SubmapFootprint fp = MakeFootprint(4, Eigen::Isometry3d::Identity(), pts, 0.1);
  ASSERT_EQ(fp.cells_submap.size(), 2u);
  EXPECT_NEAR(fp.radius_m, Eigen::Vector3d(1.05, 0.05, 0.05).norm(), 1e-6);
  EXPECT_THROW(MakeFootprint(0, kIdentity, pts, 0.0), std::invalid_argument);
  CandidateConfig bad;
  bad.min_score = 1.5;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("min_score"), std::string::npos) << why;
}

}  // namespace
}  // namespace regolith::slam
