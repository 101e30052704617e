// End-to-end scenario tests of the SLAM skeleton (issue 4) on simulated sequences with exact
// ground truth: outputs, odometry-only trajectory, SGM depth on rendered pairs, candidates.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "sim/export/depth_exr.h"
#include "slam/frontend/stereo_depth.h"
#include "tests/scenarios/scenario_fixture.h"
#include "tests/slam/frontend/depth_error_stats.h"

namespace regolith::scenarios::testing {
namespace {

const SimulatedRun& DemoDriveRun() {
  SlamSettings settings;
  settings.pipeline.matching = slam::MatchingStrategy::kNone;
  settings.pipeline.submap.max_path_m = 1.5;  // several submaps on the short quick drive
  return GetRun("scenarios/demo_drive.yaml", /*quick=*/true, "demo_drive_quick_none_1m5", settings);
}

TEST(ScenarioSlamNone, WritesEveryOutputFile) {
  const SimulatedRun& run = DemoDriveRun();
  for (const char* name : {"trajectory.tum", "odometry.tum", "submaps.csv", "constraints.csv", "map.ply",
                           "graph.g2o", "config.yaml"}) {
    const std::filesystem::path path = std::filesystem::path(run.slam_dir) / name;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_GT(std::filesystem::file_size(path), 0u) << path;
  }
  EXPECT_GE(run.slam.pipeline->submaps().size(), 2u) << "a quick demo drive spans more than one submap";
}

TEST(ScenarioSlamNone, TrajectoryEqualsOdometry) {
  const SimulatedRun& run = DemoDriveRun();
  const auto trajectory = slam::io::ReadTum(run.slam_dir + "/trajectory.tum");
  const auto odometry = slam::io::ReadTum(run.slam_dir + "/odometry.tum");
  ASSERT_EQ(trajectory.size(), run.dataset->size()) << "every frame must be in the trajectory";
  ASSERT_EQ(trajectory.size(), odometry.size());
  for (size_t i = 0; i < trajectory.size(); ++i) {
    EXPECT_EQ(trajectory[i].t_ns, odometry[i].t_ns) << "frame " << i;
    const Eigen::Isometry3d d = odometry[i].T_world_body.inverse() * trajectory[i].T_world_body;
    EXPECT_LT(d.translation().norm(), 1e-6) << "frame " << i;
    EXPECT_LT(Eigen::AngleAxisd(d.rotation()).angle(), 1e-6) << "frame " << i;
  }
}

// The odometry drifts, and the covariances the SLAM core reports for it hold against the exact
// ground truth: NEES of every odometry edge T_prev_this and every keyframe pose T_submap_kf.
// Each is one χ²(6) sample: none beyond χ²₆(0.999) = 22.5, and their mean near 6.
TEST(ScenarioSlamNone, OdometryDriftsFromGroundTruthWithinItsReportedCovariance) {
  const SimulatedRun& run = DemoDriveRun();
  const auto& odometry = run.slam.odometry;
  ASSERT_FALSE(odometry.empty());
  const Eigen::Isometry3d T_gt_end = GroundTruthAt(*run.dataset, odometry.back().t_ns);
  EXPECT_GT((odometry.back().T_world_body.translation() - T_gt_end.translation()).norm(), 1e-6)
      << "simulated odometry must drift with the default model";
  const auto& submaps = run.slam.pipeline->submaps();
  auto world_gt = [&run](const slam::Submap& s) {  // the submap frame is rigid on its origin body
    return GroundTruthAt(*run.dataset, s.first_t_ns) * s.frames.front().T_submap_body.inverse();
  };
  const Eigen::Isometry3d T_body_cam = run.dataset->calibration().T_body_cam;
  std::vector<double> nees;
  for (size_t i = 0; i < submaps.size(); ++i) {
    const slam::Submap& s = *submaps[i];
    if (i > 0) {
      const Eigen::Isometry3d T_gt = world_gt(*submaps[i - 1]).inverse() * world_gt(s);
      const slam::Vector6d xi = slam::Ominus(T_gt, s.T_prev_this.T);
      nees.push_back(xi.dot(s.T_prev_this.cov.ldlt().solve(xi)));
    }
    for (size_t k = 1; k < s.keyframes.size(); ++k) {
      const slam::Keyframe& kf = s.keyframes[k];
      const Eigen::Isometry3d T_gt = world_gt(s).inverse() * GroundTruthAt(*run.dataset, kf.t_ns) * T_body_cam;
      const slam::Vector6d xi = slam::Ominus(T_gt, kf.T_submap_kf);
      nees.push_back(xi.dot(kf.cov_submap_kf.ldlt().solve(xi)));
    }
  }
  ASSERT_GE(nees.size(), 4u) << "edges and keyframes of the quick drive";
  double mean = 0.0;
  for (size_t i = 0; i < nees.size(); ++i) {
    EXPECT_LT(nees[i], 22.5) << "sample " << i << ": error far outside the reported covariance";
    mean += nees[i] / nees.size();
  }
  RecordProperty("odometry_nees_mean", std::to_string(mean));
  EXPECT_GT(mean, 1.5) << "covariance far too large for the drift (" << nees.size() << " samples)";
  EXPECT_LT(mean, 14.0) << "covariance far too small for the drift (" << nees.size() << " samples)";
}

// Issue 4: SGM depth on a rendered pair: median depth error below 2 % within 4 m; issue 13: and
// no scale bias (signed mean) and a bounded 90th percentile, which a 1.5 % scale error fails.
TEST(ScenarioSgmDepth, ErrorOnRenderedPairsIsSmallAndUnbiasedWithinFourMetres) {
  const SimulatedRun& run = DemoDriveRun();
  const slam::StereoDepthConfig config;
  for (size_t i : {run.dataset->size() / 3, 2 * run.dataset->size() / 3}) {
    const slam::StereoFrame frame = run.dataset->LoadFrame(i);
    const cv::Mat disparity = slam::ComputeDisparity(frame.left, frame.right, config);
    const cv::Mat depth = slam::DisparityToDepth(disparity, run.dataset->calibration());
    const cv::Mat gt = sim::ReadDepthExr(run.dataset_dir + "/depth/" + std::to_string(frame.t_ns) + ".exr");
    std::vector<double> rel;
    int considered = 0;
    for (int v = 0; v < gt.rows; ++v) {
      for (int u = 0; u < gt.cols; ++u) {
        const float z_gt = gt.at<float>(v, u), z = depth.at<float>(v, u);
        if (z_gt <= 0.f || z_gt > 4.f) continue;
        ++considered;
        if (z > 0.f) rel.push_back((z - z_gt) / z_gt);
      }
    }
    ASSERT_GT(considered, 1000) << "frame " << i << " sees ground within 4 m";
    EXPECT_GT(double(rel.size()) / considered, 0.5) << "frame " << i << ": SGM must cover most near ground";
    const slam::testing::ErrorStats stats = slam::testing::Stats(rel);
    std::printf("frame %zu: median |e| %.4f, mean e %+.4f, p90 |e| %.4f over %zu px\n", i, stats.median_abs,
                stats.mean_signed, stats.p90_abs, rel.size());
    EXPECT_LT(stats.median_abs, 0.02) << "frame " << i << ": median relative depth error";
    // Measured +0.47 % and +0.58 % (p90 3.2–3.6 %); a 1.5 % scale error of either sign passes 0.9 %.
    EXPECT_LT(std::abs(stats.mean_signed), 0.009) << "frame " << i << ": mean signed relative depth error (scale bias)";
    EXPECT_LT(stats.p90_abs, 0.05) << "frame " << i << ": 90th percentile of the relative depth error";
  }
}

// Ground-truth overlap of two submap clouds, defined as the queue defines it but with exact poses
// and no inflation: the fraction of a's points (world frame) with a point of b within radius_m.
double GroundTruthOverlap(const SimulatedRun& run, const slam::Submap& a, const slam::Submap& b, double radius_m) {
  auto world_cells = [&run](const slam::Submap& s) {
    const Eigen::Isometry3d T_world_submap = GroundTruthAt(*run.dataset, s.frames.front().t_ns) *
                                             s.frames.front().T_submap_body.inverse();
    std::vector<Eigen::Vector3d> cells;
    for (const auto& p : s.cloud->points) cells.push_back(T_world_submap * p.getVector3fMap().cast<double>());
    return cells;
  };
  const auto cells_a = world_cells(a), cells_b = world_cells(b);
  auto key = [radius_m](const Eigen::Vector3d& p) {
    return std::array<int64_t, 3>{int64_t(std::floor(p.x() / radius_m)), int64_t(std::floor(p.y() / radius_m)),
                                  int64_t(std::floor(p.z() / radius_m))};
  };
  std::map<std::array<int64_t, 3>, std::vector<Eigen::Vector3d>> grid_b;
  for (const auto& p : cells_b) grid_b[key(p)].push_back(p);
  int hits = 0;
  for (const auto& p : cells_a) {
    const auto c = key(p);
    bool hit = false;
    for (int dx = -1; dx <= 1 && !hit; ++dx)
      for (int dy = -1; dy <= 1 && !hit; ++dy)
        for (int dz = -1; dz <= 1 && !hit; ++dz) {
          const auto it = grid_b.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid_b.end()) continue;
          for (const auto& q : it->second) hit = hit || (q - p).norm() < radius_m;
        }
    hits += hit ? 1 : 0;
  }
  return cells_a.empty() ? 0.0 : double(hits) / cells_a.size();
}

// Issue 4: on a simulated path, the candidate queue proposes the revisit of site A and never a
// pair whose clouds never overlapped (site A vs. site B, 17 m apart).
TEST(ScenarioCandidates, QueuesTheRevisitAndNeverAPairThatNeverOverlapped) {
  SlamSettings settings;
  const SimulatedRun& run = GetRun("tests/scenarios/data/two_sites.yaml", false, "two_sites_none_17m", settings);
  const auto& submaps = run.slam.pipeline->submaps();
  std::set<std::pair<int64_t, int64_t>> queued;
  for (const auto& c : run.slam.pipeline->constraints()) queued.insert({c.query_id, c.match_id});
  int never_overlapped = 0, revisits = 0;
  const int separation = settings.pipeline.candidates.min_separation;
  for (size_t q = 0; q < submaps.size(); ++q) {
    for (size_t m = 0; m + separation <= q; ++m) {
      const double overlap =
          GroundTruthOverlap(run, *submaps[q], *submaps[m], settings.pipeline.candidates.match_radius_m);
      const bool is_queued = queued.count({int64_t(q), int64_t(m)}) > 0;
      if (overlap == 0.0) {
        ++never_overlapped;
        EXPECT_FALSE(is_queued) << "submaps " << q << " and " << m << " never overlapped but were queued";
      }
      if (overlap > settings.pipeline.candidates.min_score + 0.2) {  // clearly above the queue threshold
        ++revisits;
        EXPECT_TRUE(is_queued) << "submaps " << q << " and " << m << " overlap " << overlap << " but were not queued";
      }
    }
  }
  EXPECT_GT(never_overlapped, 10) << "the fixture must contain pairs that never overlapped";
  EXPECT_GE(revisits, 1) << "the fixture must contain a revisit";
}

}  // namespace
}  // namespace regolith::scenarios::testing
