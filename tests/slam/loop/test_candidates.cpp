// CandidateQueue on a synthetic out-and-back traverse: the return pass revisits the outbound
// submaps 1 m to the side; submaps far apart never overlapped.
#include "slam/loop/candidates.h"

#include <gtest/gtest.h>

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
