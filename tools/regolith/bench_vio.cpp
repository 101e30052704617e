// `regolith bench vio`: time per frame of the stereo VIO plus the SGM depth frame the pipeline
// computes for the same frame (disparity and camera cloud), against bare OpenCV KLT (Shi–Tomasi
// corners tracked by calcOpticalFlowPyrLK, no checks) plus the same depth, on the same frames in
// the same run (issue 11). Each is timed with the depth computed concurrently, as FrontEnd does
// (ProcessOdometryAndDepth), and one after the other. Frames of a scenario are rendered into
// memory first, so rendering is not timed.
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <tbb/task_group.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "scenarios/adapter.h"
#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "sim/motion/imu.h"
#include "sim/motion/trajectory.h"
#include "sim/render/renderer.h"
#include "slam/frontend/odometry_and_depth.h"
#include "slam/frontend/stereo_depth.h"
#include "slam/frontend/vio/vio_odometry.h"
#include "terrain/terrain.h"
#include "tools/regolith/bench.h"

namespace {

namespace sc = regolith::scenarios;
namespace slam = regolith::slam;
using Clock = std::chrono::steady_clock;

struct VioBenchArgs {
  std::string scenario = "scenarios/lab.yaml";
  int frames = 120;
  bool quick = false;
};

struct Stats {
  double mean_ms = 0, p95_ms = 0;
};

Stats Summarize(std::vector<double> ms) {
  Stats s;
  if (ms.empty()) return s;
  s.mean_ms = std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
  std::sort(ms.begin(), ms.end());
  s.p95_ms = ms[std::min(ms.size() - 1, static_cast<size_t>(0.95 * ms.size()))];
  return s;
}

double Ms(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct VioTimes {
  std::vector<double> ms;  ///< per frame with a VIO estimate [ms]
  int valid = 0;
  slam::VioOdometry::Timings stages;
};

// Time per frame of the VIO and the pipeline's SGM depth, concurrently or one after the other.
VioTimes TimeVio(const std::vector<slam::StereoFrame>& stereo, const std::vector<regolith::sim::ImuMeasurement>& imu,
                 const regolith::sim::Trajectory& trajectory, const slam::StereoCalibration& calib,
                 const slam::StereoDepthConfig& depth_config, bool concurrent) {
  slam::VioOdometry vio(slam::VioConfig{}, calib);
  vio.SetInitialPose(trajectory.At(0).T_world_body);
  VioTimes out;
  size_t next_imu = 0;
  for (const slam::StereoFrame& f : stereo) {
    for (; next_imu < imu.size() && imu[next_imu].t_ns <= f.t_ns; ++next_imu) vio.ProcessImu(sc::ToImuSample(imu[next_imu]));
    const auto t0 = Clock::now();
    slam::OdometryEstimate est;
    if (concurrent) {
      est = slam::ProcessOdometryAndDepth(vio, f, calib, depth_config).odometry;
    } else {
      est = vio.ProcessFrame(f);
      const slam::DepthFrame depth = slam::ComputeDepthFrame(f, calib, depth_config);
    }
    const double ms = Ms(t0);
    if (est.valid && vio.initialized()) {
      out.ms.push_back(ms);
      ++out.valid;
    }
  }
  out.stages = vio.timings();
  return out;
}

// Bare OpenCV KLT on as many corners as the VIO tracks, plus the same SGM depth.
std::vector<double> TimeBareKlt(const std::vector<slam::StereoFrame>& stereo, const slam::StereoCalibration& calib,
                                const slam::StereoDepthConfig& depth_config, bool concurrent) {
  const int corners = slam::VioConfig{}.tracker.max_features;
  std::vector<double> ms;
  std::vector<cv::Point2f> previous;
  cv::Mat previous_image;
  for (const slam::StereoFrame& f : stereo) {
    const auto t0 = Clock::now();
    tbb::task_group depth_task;
    slam::DepthFrame depth;
    if (concurrent) depth_task.run([&] { depth = slam::ComputeDepthFrame(f, calib, depth_config); });
    if (!previous_image.empty() && !previous.empty()) {
      std::vector<cv::Point2f> next;
      std::vector<uchar> status;
      std::vector<float> err;
      cv::calcOpticalFlowPyrLK(previous_image, f.left, previous, next, status, err);
    }
    cv::goodFeaturesToTrack(f.left, previous, corners, 0.005, 12.0);
    previous_image = f.left;
    if (concurrent) depth_task.wait();
    else depth = slam::ComputeDepthFrame(f, calib, depth_config);
    ms.push_back(Ms(t0));
  }
  return ms;
}

int Run(const VioBenchArgs& a) {
  sc::LoadOptions options;
  options.quick = a.quick;
  const sc::Scenario s = sc::LoadScenario(a.scenario, options);
  const regolith::terrain::Terrain terrain = regolith::terrain::Generate(s.terrain);
  const regolith::sim::Trajectory trajectory(sc::ScenarioPath(s), terrain.height);
  const int frames = std::min(a.frames, sc::FrameCount(s, trajectory.duration_s(), 0));
  const regolith::sim::SensorTruth sensors = sc::ScenarioSensorTruth(s);  // the scenario's `sensors:` errors
  const std::vector<regolith::sim::ImuMeasurement> imu = regolith::sim::SimulateImu(trajectory, s.imu, s.seed, sensors.imu);
  const std::unique_ptr<regolith::sim::StereoRenderer> renderer_of = sc::ScenarioRenderer(s, terrain, trajectory, sensors);
  const regolith::sim::StereoRenderer& renderer = *renderer_of;
  sc::FrameSource source(s, trajectory, renderer);
  const slam::io::StereoRectifier rectifier = sc::ToRectifier(s.rig);
  std::vector<slam::StereoFrame> stereo;
  for (int k = 0; k < frames; ++k) {
    const int64_t t_ns = sc::FrameTimeNs(s, k);
    stereo.push_back(sc::ToStereoFrame(t_ns, source.Render(k, t_ns), rectifier));
  }
  const slam::StereoCalibration calib = rectifier.calibration();
  const slam::StereoDepthConfig depth_config;

  // The VIO with the SGM depth the pipeline computes per frame, both as FrontEnd runs them
  // (concurrently, ProcessOdometryAndDepth) and one after the other (before/after figure).
  const VioTimes concurrent = TimeVio(stereo, imu, trajectory, calib, depth_config, true);
  const VioTimes sequential = TimeVio(stereo, imu, trajectory, calib, depth_config, false);
  // Baseline: bare OpenCV KLT on as many corners, plus the same SGM depth, likewise both ways.
  const std::vector<double> base_ms = TimeBareKlt(stereo, calib, depth_config, false);
  const std::vector<double> base_concurrent_ms = TimeBareKlt(stereo, calib, depth_config, true);
  const Stats v = Summarize(concurrent.ms), vs = Summarize(sequential.ms), b = Summarize(base_ms),
              bc = Summarize(base_concurrent_ms);
  std::printf("scenario: %s%s, %dx%d, %d frames (%d with a VIO estimate)\n", a.scenario.c_str(), a.quick ? " (quick)" : "",
              calib.width, calib.height, frames, concurrent.valid);
  std::printf("vio_plus_sgm_mean_ms: %.1f\n", v.mean_ms);
  std::printf("vio_plus_sgm_p95_ms: %.1f\n", v.p95_ms);
  std::printf("vio_then_sgm_mean_ms: %.1f\n", vs.mean_ms);
  std::printf("vio_then_sgm_p95_ms: %.1f\n", vs.p95_ms);
  std::printf("bare_klt_plus_sgm_mean_ms: %.1f\n", b.mean_ms);
  std::printf("bare_klt_plus_sgm_p95_ms: %.1f\n", b.p95_ms);
  std::printf("bare_klt_parallel_sgm_mean_ms: %.1f\n", bc.mean_ms);
  std::printf("ratio_vio_vs_bare_klt_sgm: %.2f\n", b.mean_ms > 0 ? v.mean_ms / b.mean_ms : 0.0);
  std::printf("ratio_vio_vs_bare_klt_parallel_sgm: %.2f\n", bc.mean_ms > 0 ? v.mean_ms / bc.mean_ms : 0.0);
  const auto& st = sequential.stages;
  const double n = std::max(1, sequential.valid);
  std::printf("vio_stage_mean_ms: tracking %.1f, optimisation %.1f, covariance %.1f, marginalisation %.1f\n",
              1e3 * st.tracking_s / n, 1e3 * st.optimization_s / n, 1e3 * st.covariance_s / n,
              1e3 * st.marginalization_s / n);
  return 0;
}

const regolith::tools::BenchRegistrar kVio{
    "vio", "Stereo VIO + SGM per frame vs bare OpenCV KLT + SGM (same frames, same run)", [](CLI::App& sub) {
      auto a = std::make_shared<VioBenchArgs>();
      sub.add_option("--scenario", a->scenario, "Scenario file whose first frames are timed");
      sub.add_option("--frames", a->frames, "Frames to render and time")->check(regolith::tools::IntegerIn(10, 100000));
      sub.add_flag("--quick", a->quick, "Use the scenario's quick form");
      return [a] { return Run(*a); };
    }};

}  // namespace
