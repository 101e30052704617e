// Issue 13 "Submap clouds true to the surface": on quick etna-terrain data, every submap point is
// compared with the exact depth the dataset carries (depth/<t_ns>.exr of the frames that built
// the submap, through the frames' own odometry poses, so that drift does not count as depth
// error). A point is on the surface when some frame of its submap sees the exact surface within
// max(3σ_z, 0.1 m) of it along the ray, σ_z = z²·σ_d/(f·b). Points on sky pixels (depth 0) and
// points no frame confirms are outliers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/export/depth_exr.h"
#include "tests/scenarios/scenario_fixture.h"

namespace regolith::scenarios::testing {
namespace {

constexpr double kSigmaDisparityPx = 0.25;  ///< σ_d of SGM used for the 3σ_z tolerance [px]
constexpr double kMinToleranceM = 0.1;      ///< the tolerance is never below this [m]

// The quick demo drive (etna terrain, 344×256, fx 290, the quick etna rig), shared with
// test_slam_pipeline_scenario.cpp through the same key and settings (one simulation per binary).
const SimulatedRun& EtnaQuickRun() {
  SlamSettings settings;
  settings.pipeline.matching = slam::MatchingStrategy::kNone;
  settings.pipeline.submap.max_path_m = 1.5;  // several submaps on the short quick drive
  return GetRun("scenarios/demo_drive.yaml", /*quick=*/true, "demo_drive_quick_none_1m5", settings);
}

struct SurfaceCheck {
  size_t points = 0;
  size_t outliers = 0;       ///< no frame confirms the point within its tolerance
  size_t far_outliers = 0;   ///< ... and it is more than 1 m off in every frame that sees it
};

// Checks the points of one submap against the exact depth of each of its frames.
SurfaceCheck CheckSubmap(const SimulatedRun& run, const slam::Submap& submap) {
  const slam::StereoCalibration& calib = run.dataset->calibration();
  const double fb = calib.fx() * calib.baseline_m;
  const size_t n = submap.cloud->size();
  std::vector<char> confirmed(n, 0);
  std::vector<double> best_error(n, 1e9);
  for (const slam::SubmapFramePose& frame : submap.frames) {
    const cv::Mat gt = sim::ReadDepthExr(run.dataset_dir + "/depth/" + std::to_string(frame.t_ns) + ".exr");
    const Eigen::Isometry3d T_cam_submap = (frame.T_submap_body * calib.T_body_cam).inverse();
    for (size_t i = 0; i < n; ++i) {
      if (confirmed[i]) continue;
      const Eigen::Vector3d p = T_cam_submap * submap.cloud->points[i].getVector3fMap().cast<double>();
      if (p.z() < 0.05) continue;
      const int u = static_cast<int>(std::lround(calib.fx() * p.x() / p.z() + calib.cx()));
      const int v = static_cast<int>(std::lround(calib.fy() * p.y() / p.z() + calib.cy()));
      if (u < 0 || v < 0 || u >= gt.cols || v >= gt.rows) continue;
      const double z_gt = gt.at<float>(v, u);
      const double error = z_gt > 0.0 ? std::abs(p.z() - z_gt) : 1e9;  // sky: no surface at all
      const double tolerance = std::max(3.0 * z_gt * z_gt * kSigmaDisparityPx / fb, kMinToleranceM);
      best_error[i] = std::min(best_error[i], error);
      if (error <= tolerance) confirmed[i] = 1;
    }
  }
  SurfaceCheck check;
  check.points = n;
  for (size_t i = 0; i < n; ++i) {
    check.outliers += confirmed[i] ? 0 : 1;
    check.far_outliers += (!confirmed[i] && best_error[i] > 1.0) ? 1 : 0;
  }
  return check;
}

/// Outlier fraction over every submap of a run; prints one line per submap.
double OutlierFraction(const SimulatedRun& run, const std::vector<slam::SubmapPtr>& submaps, const char* label) {
  SurfaceCheck total;
  for (const auto& submap : submaps) {
    const SurfaceCheck c = CheckSubmap(run, *submap);
    std::printf("%s submap %d: %zu points, %zu outliers (%.3f %%), %zu more than 1 m off\n", label, submap->id,
                c.points, c.outliers, 100.0 * c.outliers / std::max<size_t>(c.points, 1), c.far_outliers);
    EXPECT_GT(c.points, 500u) << label << " submap " << submap->id << " must keep a usable cloud";
    total.points += c.points;
    total.outliers += c.outliers;
    total.far_outliers += c.far_outliers;
  }
  const double fraction = double(total.outliers) / std::max<size_t>(total.points, 1);
  std::printf("%s all submaps: %zu points, outlier fraction %.4f %% (%zu more than 1 m off)\n", label, total.points,
              100.0 * fraction, total.far_outliers);
  return fraction;
}

TEST(ScenarioSubmapClouds, AtMostHalfAPercentOfPointsOffTheTrueSurface) {
  const SimulatedRun& run = EtnaQuickRun();
  const auto& submaps = run.slam.pipeline->submaps();
  ASSERT_GE(submaps.size(), 2u) << "the quick drive spans several submaps";
  const double fraction = OutlierFraction(run, submaps, "filtered");
  RecordProperty("outlier_fraction", std::to_string(fraction));
  EXPECT_LE(fraction, 0.005) << "submap points more than max(3 sigma_z, 0.1 m) off the true surface";
}

// The same dataset with the filters off (fixed 6 m range, no texture check, every voxel kept):
// the outliers are back, so the check above can tell filtered clouds from raw ones.
TEST(ScenarioSubmapClouds, WithoutTheFiltersTheOutliersAreBack) {
  const SimulatedRun& run = EtnaQuickRun();
  SlamSettings legacy;
  ApplyDatasetScenario(run.dataset_dir, &legacy);
  legacy.pipeline.matching = slam::MatchingStrategy::kNone;
  legacy.pipeline.depth.max_range_m = 6.0;
  legacy.pipeline.depth.max_depth_sigma_m = 1e6;
  legacy.pipeline.depth.min_texture_grey = 0.0;
  legacy.pipeline.submap.min_voxel_frames = 1;
  legacy.pipeline.submap.max_path_m = 1.5;
  const SlamRunResult raw = RunSlamOnDataset(*run.dataset, legacy);
  const double fraction = OutlierFraction(run, raw.pipeline->submaps(), "unfiltered");
  RecordProperty("unfiltered_outlier_fraction", std::to_string(fraction));
  EXPECT_GT(fraction, 0.01) << "without range, texture and multi-frame checks the clouds carry the issue's outliers";
}

// The texture test removes sky and flat shadow, not ground: SGM keeps its validity on the surface
// within 6 m (the measure of `regolith bench realism`) within 1 point of the validity without
// it. Measured min_texture_grey 0.5 / 0.75 / 1.0 / 1.25: validity 0.785 / 0.784 / 0.768 / 0.709
// (0.785 without), outliers 0.59 / 0.36 / 0.22 / 0.10 % (0.62 % with range and 2 frames only).
TEST(ScenarioSubmapClouds, TextureTestKeepsTheSgmValidityOnTheSurface) {
  const SimulatedRun& run = EtnaQuickRun();
  slam::StereoDepthConfig with, without;
  without.min_texture_grey = 0.0;
  for (size_t i : {run.dataset->size() / 3, 2 * run.dataset->size() / 3}) {
    const slam::StereoFrame frame = run.dataset->LoadFrame(i);
    const cv::Mat gt = sim::ReadDepthExr(run.dataset_dir + "/depth/" + std::to_string(frame.t_ns) + ".exr");
    const cv::Mat surface = (gt > 0.0f) & (gt < 6.0f);
    auto validity = [&](const slam::StereoDepthConfig& c) {
      const cv::Mat valid = slam::ComputeDisparity(frame.left, frame.right, c) > 0.0f;
      return double(cv::countNonZero(valid & surface)) / std::max(1, cv::countNonZero(surface));
    };
    const double v_with = validity(with), v_without = validity(without);
    std::printf("frame %zu: SGM validity on the surface within 6 m %.4f with the texture test, %.4f without\n", i,
                v_with, v_without);
    EXPECT_GE(v_with, v_without - 0.01) << "frame " << i << ": the texture test must not remove textured ground";
  }
}

}  // namespace
}  // namespace regolith::scenarios::testing
