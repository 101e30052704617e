// The stereo VIO (issue 11) on a rendered CI-sized loop with IMU noise and a non-zero gyro
// bias, driven through the sim→slam adapter and scored against the exact ground truth: drift
// over 5 m segments, roll and pitch, gyro bias convergence; and recovery from a black frame, a
// dropped frame and a 0.5 s IMU gap, each reported as what it is.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "scenarios/adapter.h"
#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "sim/motion/imu.h"
#include "sim/motion/trajectory.h"
#include "sim/render/renderer.h"
#include "slam/common/se3.h"
#include "slam/frontend/vio/feature_tracker.h"
#include "slam/frontend/vio/vio_odometry.h"
#include "terrain/terrain.h"

namespace regolith::scenarios {
namespace {

// The quick lab loop (scenarios/lab.yaml, one lap) with a 0.2°/s-class gyro bias to estimate.
const char* kLoop = R"(name: vio_lab_loop
seed: 5
terrain: {preset: lab, size_m: 8, resolution_m: 0.04}
rig: {width: 344, height: 256, fx: 290, rate_hz: 5}
imu: {rate_hz: 200, gyro_bias_init: [0.003, -0.002, 0.004], accel_bias_init: [0.02, -0.03, 0.01]}
path:
  start: [-1.5, -1.5]
  speed_mps: 0.3
  max_yaw_rate_dps: 45
  segments:
    - stop: {duration_s: 2}
    - waypoints: [[1.5, -1.5], [1.5, 1.5], [-1.5, 1.5], [-1.5, -1.2]]
lighting: [{from_s: 0, sun_azimuth_deg: 120, sun_elevation_deg: 45}]
)";

struct Events {
  int black_frame = -1;                   ///< this frame's left image is all zero
  int dropped_frame = -1;                 ///< this frame never reaches the VIO
  double imu_gap_from_s = -1, imu_gap_s = 0;  ///< IMU samples in this window are lost
};

struct Drive {
  std::map<int64_t, Eigen::Isometry3d> estimate, truth;
  std::map<int64_t, slam::Matrix6d> cov;  ///< reported Σ of the estimate
  std::map<int64_t, std::string> invalid;  ///< frames without an estimate and why
  std::vector<slam::VioOdometry::Loss> losses;
  Eigen::Vector3d gyro_bias_est, gyro_bias_true;
  int reinitialized = 0;
};

Drive RunVio(const Events& ev) {
  const Scenario s = ParseScenarioText(kLoop, "vio_lab_loop.yaml");
  const terrain::Terrain terrain = terrain::Generate(s.terrain);
  const sim::Trajectory trajectory(ScenarioPath(s), terrain.height);
  const int frames = FrameCount(s, trajectory.duration_s(), 0);
  const std::vector<sim::ImuMeasurement> imu = sim::SimulateImu(trajectory, s.imu, s.seed);
  const sim::StereoRenderer renderer(terrain, s.rig, s.render);
  FrameSource source(s, trajectory, renderer);
  const slam::io::StereoRectifier rectifier = ToRectifier(s.rig);
  slam::VioOdometry vio(slam::VioConfig{}, rectifier.calibration());
  vio.SetInitialPose(trajectory.At(0).T_world_body);
  Drive d;
  size_t next_imu = 0;
  for (int k = 0; k < frames; ++k) {
    const int64_t t_ns = FrameTimeNs(s, k);
    slam::StereoFrame frame = ToStereoFrame(t_ns, source.Render(k, t_ns), rectifier);
    for (; next_imu < imu.size() && imu[next_imu].t_ns <= t_ns; ++next_imu) {
      const double t_s = 1e-9 * imu[next_imu].t_ns;
      if (t_s >= ev.imu_gap_from_s && t_s < ev.imu_gap_from_s + ev.imu_gap_s) continue;
      vio.ProcessImu(ToImuSample(imu[next_imu]));
      d.gyro_bias_true = imu[next_imu].gyro_bias;
    }
    if (k == ev.dropped_frame) continue;
    if (k == ev.black_frame) frame.left.setTo(0);
    const slam::OdometryEstimate est = vio.ProcessFrame(frame);
    if (!est.valid) {
      d.invalid[t_ns] = est.reason;
      continue;
    }
    d.reinitialized += est.reinitialized ? 1 : 0;
    d.estimate[t_ns] = est.T_odom_body;
    d.cov[t_ns] = est.cov;
    d.truth[t_ns] = trajectory.At(t_ns).T_world_body;
  }
  d.losses = vio.losses();
  d.gyro_bias_est = vio.gyro_bias();
  return d;
}

struct Accuracy {
  double rpe_mean = 0, rpe_max = 0;  ///< translation error over 5 m segments / 5 m
  double tilt_max_deg = 0;           ///< worst roll/pitch error (angle between gravity directions)
  double nees_mean = 0;              ///< mean ξᵀΣ⁻¹ξ of the pose error against the reported Σ (6-dof)
  int segments = 0;
};

Accuracy Score(const Drive& d, double segment_m) {
  std::vector<int64_t> ts;
  for (const auto& [t, T] : d.estimate) ts.push_back(t);
  std::vector<double> dist(ts.size(), 0.0);
  for (size_t i = 1; i < ts.size(); ++i)
    dist[i] = dist[i - 1] + (d.truth.at(ts[i]).translation() - d.truth.at(ts[i - 1]).translation()).norm();
  Accuracy a;
  double sum = 0;
  for (size_t i = 0; i < ts.size(); ++i) {
    const auto j = std::lower_bound(dist.begin(), dist.end(), dist[i] + segment_m) - dist.begin();
    if (static_cast<size_t>(j) >= ts.size()) break;
    const Eigen::Isometry3d rel_gt = d.truth.at(ts[i]).inverse() * d.truth.at(ts[j]);
    const Eigen::Isometry3d rel_est = d.estimate.at(ts[i]).inverse() * d.estimate.at(ts[j]);
    const double e = (rel_est.translation() - rel_gt.translation()).norm() / (dist[j] - dist[i]);
    sum += e;
    a.rpe_max = std::max(a.rpe_max, e);
    ++a.segments;
  }
  a.rpe_mean = a.segments ? sum / a.segments : NAN;
  for (const int64_t t : ts) {
    const Eigen::Vector3d g_est = d.estimate.at(t).linear().transpose() * -Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d g_gt = d.truth.at(t).linear().transpose() * -Eigen::Vector3d::UnitZ();
    a.tilt_max_deg = std::max(a.tilt_max_deg, std::acos(std::clamp(g_est.dot(g_gt), -1.0, 1.0)) * 180.0 / M_PI);
  }
  double nees = 0;
  int n = 0;
  for (const int64_t t : ts) {
    const slam::Vector6d xi = slam::Ominus(d.truth.at(t), d.estimate.at(t));  // T_gt = T_est·Exp(ξ)
    const slam::Matrix6d& S = d.cov.at(t);
    if (S.trace() <= 0) continue;
    nees += xi.dot(S.ldlt().solve(xi));
    ++n;
  }
  a.nees_mean = n ? nees / n : NAN;
  return a;
}

// Measured 2026-12-24 (seed 5): RPE over 5 m 0.29 % mean / 0.55 % worst, worst tilt 0.29°,
// gyro bias error 0.25 mrad/s, no tracking loss, mean NEES 9.1. The same day, before the
// random-walk pixel σ: 0.28 % / 0.58 %, 0.40°, 0.18 mrad/s, NEES 14; before corners had one
// quality threshold for the whole image: 0.33 % / 0.53 %, 0.47°, 0.38 mrad/s, NEES 28. Before the tracker's
// photometric normalisation (240880d): 1.57 % / 2.23 %, 0.52°, and one loss in the sharp turn at 15.4 s,
// whose 10°/1 m covariance then hid the overconfidence (NEES 6.3). The bounds leave the margin
// of a CI test (the numbers move by ~0.3 % between builds: floating-point order changes which
// tracks RANSAC keeps).
TEST(ScenarioVio, QuickLabLoopDriftsLittleAndEstimatesTheGyroBias) {
  const Drive d = RunVio(Events{});
  EXPECT_TRUE(d.losses.empty()) << d.losses.size() << " losses, the first: " << d.losses.front().reason;
  ASSERT_GT(d.estimate.size(), 200u);
  for (const auto& [t, why] : d.invalid)
    EXPECT_TRUE(why.find("initialising") != std::string::npos || why.find("tracking lost") != std::string::npos) << why;
  const Accuracy a = Score(d, 5.0);
  std::cout << "VIO quick lab loop: RPE(5 m) mean " << 100 * a.rpe_mean << " % max " << 100 * a.rpe_max
            << " %, worst tilt " << a.tilt_max_deg << " deg, gyro bias error " << (d.gyro_bias_est - d.gyro_bias_true).norm()
            << " rad/s, losses " << d.losses.size() << ", mean NEES " << a.nees_mean << " (6-dof)\n";
  ASSERT_GT(a.segments, 50);
  EXPECT_LT(a.rpe_mean, 0.01) << "mean translation drift over 5 m segments";
  EXPECT_LT(a.rpe_max, 0.02) << "worst translation drift over 5 m segments";
  EXPECT_LT(a.tilt_max_deg, 1.0) << "roll/pitch error";
  // The reported covariance: issue 11 asks for a mean NEES within a factor 2 of 6 (3–12), which
  // this build meets (9.1). Without the random-walk pixel σ it was 14, with noise corners on
  // the lab wall 28, and with a landmark kept without its Schur complement (fixed in 41992ff)
  // 286 on quick lab_long.
  EXPECT_GT(a.nees_mean, 3.0) << "reported covariance too large";
  EXPECT_LT(a.nees_mean, 12.0) << "reported covariance too small (over-confident)";
  // The bias started at (3, −2, 4) mrad/s; the stationary start alone gives it to ~0.3 mrad/s.
  EXPECT_LT((d.gyro_bias_est - d.gyro_bias_true).norm(), 1e-3)
      << "estimated " << d.gyro_bias_est.transpose() << " true " << d.gyro_bias_true.transpose();
}

TEST(ScenarioVio, BlackFrameDroppedFrameAndImuGapAreReportedAndRecoveredFrom) {
  Events ev;
  ev.black_frame = 60;      // 12 s, driving
  ev.dropped_frame = 100;   // 20 s
  ev.imu_gap_from_s = 30.0;
  ev.imu_gap_s = 0.5;
  const Drive d = RunVio(ev);
  for (const auto& l : d.losses) std::cerr << "loss at " << 1e-9 * l.t_ns << " s: " << l.reason << "\n";
  // The gap is reported once, as what it is (the turn at 15.4 s may add its own loss); the one
  // black frame is within max_bridge_s of the frame before, so the IMU bridges it: no loss.
  int black = 0, gap = 0;
  for (const auto& l : d.losses) {
    if (l.reason.find("black frame") != std::string::npos) {
      ++black;
      EXPECT_NEAR(1e-9 * l.t_ns, 12.0, 1e-6);
    }
    if (l.reason.find("IMU gap") != std::string::npos) {
      ++gap;
      EXPECT_NEAR(1e-9 * l.t_ns, 30.2, 1e-6) << l.reason;
    }
  }
  EXPECT_EQ(black, 0) << "a single black frame is bridged by the IMU, not a tracking loss";
  EXPECT_EQ(gap, 1);
  EXPECT_LE(d.losses.size(), 3u);
  EXPECT_EQ(d.reinitialized, static_cast<int>(d.losses.size())) << "each loss is followed by one re-initialised estimate";
  // The frame after each event has an estimate again (the dropped frame is only a longer step).
  for (double t_s : {12.2, 20.2, 30.6}) EXPECT_TRUE(d.estimate.count(static_cast<int64_t>(std::llround(t_s * 1e9)))) << t_s;
  const Accuracy a = Score(d, 5.0);
  EXPECT_LT(a.rpe_mean, 0.05) << "drift with the three events";
  EXPECT_LT(a.tilt_max_deg, 2.0);
}

}  // namespace
}  // namespace regolith::scenarios

namespace regolith::scenarios {
namespace {

// The quick lab loop rendered frame by frame and tracked as the VIO tracks it, each frame's KLT
// started at the exact rotation's infinite homography (the gyro prediction of an exact gyro).
class TrackedLoop {
 public:
  TrackedLoop()
      : s_(ParseScenarioText(kLoop, "vio_lab_loop.yaml")),
        terrain_(terrain::Generate(s_.terrain)),
        trajectory_(ScenarioPath(s_), terrain_.height),
        renderer_(terrain_, s_.rig, s_.render),
        source_(s_, trajectory_, renderer_),
        rectifier_(ToRectifier(s_.rig)),
        tracker_(slam::FeatureTrackerConfig{}) {}
  int frames() const { return FrameCount(s_, trajectory_.duration_s(), 0); }
  const Eigen::Matrix3d& K() const { return rectifier_.calibration().K; }
  double baseline_m() const { return rectifier_.calibration().baseline_m; }
  /// Renders and tracks the next frame; `pair` receives its images, depth and exact poses.
  const std::vector<slam::vio::Track>& Next(sim::StereoPair* pair) {
    const int64_t t_ns = FrameTimeNs(s_, k_);
    *pair = source_.Render(k_, t_ns);
    const slam::StereoFrame frame = ToStereoFrame(t_ns, *pair, rectifier_);
    const Eigen::Matrix3d H = K() * pair->T_world_left.linear().transpose() * T_world_previous_.linear() * K().inverse();
    cv::Matx33d H_cur_prev;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) H_cur_prev(i, j) = H(i, j);
    T_world_previous_ = pair->T_world_left;
    return tracker_.Process(frame.left, frame.right, k_++ ? &H_cur_prev : nullptr);
  }

 private:
  Scenario s_;
  terrain::Terrain terrain_;
  sim::Trajectory trajectory_;
  sim::StereoRenderer renderer_;
  FrameSource source_;
  slam::io::StereoRectifier rectifier_;
  slam::vio::FeatureTracker tracker_;
  Eigen::Isometry3d T_world_previous_ = Eigen::Isometry3d::Identity();
  int k_ = 0;
};

// Camera-frame point at pixel p of a z-depth image; false at a depth edge or off the depth.
bool PointAt(const cv::Mat& depth, const Eigen::Matrix3d& K, const cv::Point2f& p, Eigen::Vector3d* P) {
  const int x = cvRound(p.x), y = cvRound(p.y);
  if (x < 1 || y < 1 || x >= depth.cols - 1 || y >= depth.rows - 1) return false;
  double z_min = 0, z_max = 0;
  cv::minMaxLoc(depth(cv::Rect(x - 1, y - 1, 3, 3)), &z_min, &z_max);
  if (z_min <= 0 || z_max > 1.05 * z_min) return false;
  const double z = depth.at<float>(y, x);
  *P = Eigen::Vector3d((p.x - K(0, 2)) * z / K(0, 0), (p.y - K(1, 2)) * z / K(1, 1), z);
  return true;
}

cv::Point2f Projection(const Eigen::Matrix3d& K, const Eigen::Vector3d& P) {
  return {static_cast<float>(K(0, 0) * P.x() / P.z() + K(0, 2)), static_cast<float>(K(1, 1) * P.y() / P.z() + K(1, 2))};
}

struct TurnTrackError {
  double mean_along_flow_px = 0;  ///< mean signed error along the true flow (< 0: short of it)
  double mean_abs_px = 0;
  int tracks = 0;
};

// Tracks the left images of the quick lab's first 90° turn (frames 64–75, 45°/s at 5 Hz,
// ~34 px a frame), started as the VIO starts them: at the exact rotation's infinite
// homography. Each track is scored against the exact image motion of its point, from the
// rendered z-depth and the exact camera poses (points at depth edges are left out).
TurnTrackError TrackErrorInTheFirstTurn() {
  TrackedLoop loop;
  const Eigen::Matrix3d& K = loop.K();
  std::map<int64_t, cv::Point2f> previous;
  sim::StereoPair pair, previous_pair;
  TurnTrackError r;
  for (int k = 0; k <= 75; ++k) {
    const auto& tracks = loop.Next(&pair);
    for (const auto& t : tracks) {
      Eigen::Vector3d P0;
      if (k < 64 || t.age == 0 || !previous.count(t.id) || !PointAt(previous_pair.left.depth, K, previous[t.id], &P0))
        continue;
      const cv::Point2f exact = Projection(K, pair.T_world_left.inverse() * previous_pair.T_world_left * P0);
      const cv::Point2f flow = exact - previous[t.id];
      if (cv::norm(flow) < 5.0) continue;  // the turn's start and end
      const double along = (t.left - exact).dot(flow) / cv::norm(flow);
      r.mean_along_flow_px += along;
      r.mean_abs_px += std::abs(along);
      ++r.tracks;
    }
    previous.clear();
    for (const auto& t : tracks) previous[t.id] = t.left;
    previous_pair = pair;
  }
  if (r.tracks) {
    r.mean_along_flow_px /= r.tracks;
    r.mean_abs_px /= r.tracks;
  }
  return r;
}

// Measured 2026-12-24: mean error along the flow −0.03 px (|.| 0.26 px) over 837 tracks. With
// corners taken relative to each grid cell's best (until this test), a third of them lay on
// the blank lab wall, tracks came out −0.20 px short (−0.41 px beyond 2.5 m), and the VIO's yaw
// lost 0.2 % of every turn. The rotation-only start is itself ~1.1 px short (the translation's
// parallax), so a tracker that stops near its guess fails too.
TEST(ScenarioVio, TracksInAFastTurnAreNotPulledTowardsTheGyroGuess) {
  const TurnTrackError e = TrackErrorInTheFirstTurn();
  std::cout << "quick lab turn: " << e.tracks << " tracks, mean error along the flow " << e.mean_along_flow_px
            << " px, mean |error| " << e.mean_abs_px << " px\n";
  ASSERT_GT(e.tracks, 400);
  EXPECT_LT(std::abs(e.mean_along_flow_px), 0.1);
  EXPECT_LT(e.mean_abs_px, 0.4);
}

// |error| per axis of every track position against the exact projection of the point where the
// track was born (rendered z-depth, exact poses), by track age, over the quick lab loop.
std::vector<std::vector<double>> TrackErrorByAge(int max_age) {
  TrackedLoop loop;
  const Eigen::Matrix3d& K = loop.K();
  std::map<int64_t, Eigen::Vector3d> p_world_birth;
  std::vector<std::vector<double>> errors(max_age + 1);
  sim::StereoPair pair;
  for (int k = 0, frames = loop.frames(); k < frames; ++k) {
    for (const auto& t : loop.Next(&pair)) {
      Eigen::Vector3d P;
      if (t.age == 0) {
        if (PointAt(pair.left.depth, K, t.left, &P)) p_world_birth[t.id] = pair.T_world_left * P;
        continue;
      }
      if (!p_world_birth.count(t.id) || t.age > max_age) continue;
      const cv::Point2f exact = Projection(K, pair.T_world_left.inverse() * p_world_birth[t.id]);
      errors[t.age].push_back(std::abs(t.left.x - exact.x));
      errors[t.age].push_back(std::abs(t.left.y - exact.y));
    }
  }
  return errors;
}

// The VIO's observation model (VioConfig::pixel_sigma_growth_px) takes a track's error as a
// random walk. Measured 2026-12-24 (68th percentile of |error| per axis, ≈ 1σ): 0.24 px after
// 1 frame, 0.51 after 4, 0.71 after 7, 0.91 after 10; σ² grows by 0.10 px² a frame, a growth of
// 0.32 px/√frame; the default is 0.3. With σ fixed at 0.5 px (the model before), the quick
// scenes' NEES was 15–36 instead of 5–13.
TEST(ScenarioVio, KltTrackErrorGrowsAsTheObservationModelsRandomWalk) {
  const std::vector<std::vector<double>> errors = TrackErrorByAge(10);
  const auto sigma = [&](int age) {
    std::vector<double> e = errors[age];
    std::sort(e.begin(), e.end());
    return e[static_cast<size_t>(0.68 * (e.size() - 1))];
  };
  for (int age : {1, 4, 7, 10}) {
    ASSERT_GT(errors[age].size(), 500u) << "age " << age;
    std::cout << "track age " << age << ": sigma " << sigma(age) << " px\n";
  }
  const double growth2 = (sigma(10) * sigma(10) - sigma(1) * sigma(1)) / 9.0;
  const double model = slam::VioConfig{}.pixel_sigma_growth_px;
  std::cout << "growth " << std::sqrt(growth2) << " px/sqrt(frame), model " << model << "\n";
  EXPECT_GT(std::sqrt(growth2), 0.7 * model) << "tracks drift less than the model says";
  EXPECT_LT(std::sqrt(growth2), 1.4 * model) << "tracks drift more than the model says";
  EXPECT_LT(sigma(1), slam::VioConfig{}.pixel_sigma_px) << "one frame's error";
}

// The stereo match of every track (u_left − u_right) against the exact disparity f·b/z of the
// rendered depth at the left pixel (bilinear, smooth neighbourhoods only), over the quick lab
// loop: the 68th percentile of |error| (≈ 1σ), and how much of a track's error it keeps five
// frames later (the correlation of the two errors). Measured 2026-12-25: mean +0.046 px, 68th
// percentile 0.19 px, correlation 0.66 over 15621 pairs (issue 38's look on branch site: +0.050,
// 0.19, 0.72 over 15258). The error persists along a track, so the window's per-frame right
// residuals are not independent draws (their σ, √(0.5² + age·0.3²) px each, is larger than the
// measured one, so each alone is conservative). PointAt only checks that the neighbourhood is
// smooth; the depth is read bilinearly at the sub-pixel position.
TEST(ScenarioVio, StereoDisparityErrorAgainstTheRenderedDepth) {
  TrackedLoop loop;
  const Eigen::Matrix3d& K = loop.K();
  std::vector<double> errors;
  std::map<int64_t, std::map<int, double>> by_track;  // track id → age → error
  sim::StereoPair pair;
  for (int k = 0, frames = loop.frames(); k < frames; ++k) {
    for (const auto& t : loop.Next(&pair)) {
      Eigen::Vector3d P;
      if (!t.has_right || !PointAt(pair.left.depth, K, t.left, &P)) continue;
      cv::Mat patch;
      cv::getRectSubPix(pair.left.depth, cv::Size(1, 1), t.left, patch, CV_32F);
      const double z = patch.at<float>(0, 0);
      if (!(z > 0)) continue;
      const double e = (t.left.x - t.right.x) - K(0, 0) * loop.baseline_m() / z;
      errors.push_back(e);
      by_track[t.id][t.age] = e;
    }
  }
  ASSERT_GT(errors.size(), 1000u);
  std::vector<double> a = errors;
  for (double& x : a) x = std::abs(x);
  std::sort(a.begin(), a.end());
  double mean = 0;
  for (double x : errors) mean += x / errors.size();
  double sxx = 0, syy = 0, sxy = 0;
  int pairs = 0;
  for (const auto& [id, ages] : by_track)
    for (const auto& [age, e] : ages)
      if (ages.count(age + 5)) {
        const double f = ages.at(age + 5);
        sxx += (e - mean) * (e - mean);
        syy += (f - mean) * (f - mean);
        sxy += (e - mean) * (f - mean);
        ++pairs;
      }
  std::cout << "disparity error: mean " << mean << " px, 68th percentile of |error| " << a[static_cast<size_t>(0.68 * (a.size() - 1))]
            << " px over " << errors.size() << " matches; correlation with the same track 5 frames later "
            << sxy / std::sqrt(sxx * syy) << " (" << pairs << " pairs)\n";
  const double sigma_model = std::sqrt(2.0) * slam::VioConfig{}.pixel_sigma_px;  // u_l and u_r, independent
  EXPECT_LT(a[static_cast<size_t>(0.68 * (a.size() - 1))], sigma_model) << "the model understates the disparity noise";
  EXPECT_LT(std::abs(mean), 0.1) << "px: a disparity bias is a scale error no window can average away";
}

}  // namespace
}  // namespace regolith::scenarios
