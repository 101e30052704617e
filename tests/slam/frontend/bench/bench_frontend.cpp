// Per-frame cost of the front end at 688×512 (issue 4 target: ≤ 50 ms for depth + submap
// building on 2 cores). Every benchmark also reports its time as a ratio to bare
// cv::StereoSGBM with the same parameters, measured in the same run (DESIGN.md §5).
//
//   build-*/bin/bench_frontend [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <opencv2/calib3d.hpp>
#include <vector>

#include "slam/frontend/simulated_odometry.h"
#include "slam/submap/submap_builder.h"
#include "tests/slam/submap/rover_scene.h"

namespace regolith::slam {
namespace {

using Clock = std::chrono::steady_clock;

/// 10 Hz frames at 0.2 m/s (0.02 m per frame, keyframe every 0.5 m) with slight turning.
struct Sequence {
  StereoCalibration calib = testing::MastCalibration(1.0);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<StereoFrame> frames;
  Sequence() {
    const testing::TexturedPlane ground = testing::Ground();
    for (int k = 0; k < 50; ++k) {
      poses.push_back(testing::BodyPose(0.02 * k, 0.0, 0.004 * k));
      frames.push_back(testing::RenderStereo(ground, poses.back() * calib.T_body_cam, calib, 1.0, 100 + k));
      frames.back().t_ns = k * 100'000'000LL;
    }
  }
};

const Sequence& Seq() {
  static const Sequence seq;
  return seq;
}

double& BaselineMs() {
  static double ms = 0.0;
  return ms;
}

/// Process CPU time of all threads (OpenCV's SGBM workers included) [ms].
double ProcessCpuMs() { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Wall time per frame, its ratio to the bare-SGBM baseline, and CPU time of all threads per
/// frame (meaningful when the machine is shared: wall time then includes waiting for a core).
void Report(benchmark::State& state, Clock::duration total, double cpu_ms_start) {
  const double n = static_cast<double>(state.iterations());
  const double ms = std::chrono::duration<double, std::milli>(total).count() / n;
  state.counters["ms_per_frame"] = ms;
  state.counters["cpu_ms_all_threads"] = (ProcessCpuMs() - cpu_ms_start) / n;
  if (BaselineMs() > 0.0) state.counters["x_bare_sgbm"] = ms / BaselineMs();
}

cv::Mat BareSgbm(const StereoFrame& f, const StereoDepthConfig& c) {
  const int area = c.block_size_px * c.block_size_px;
  auto sgbm = cv::StereoSGBM::create(c.min_disparity_px, c.num_disparities_px, c.block_size_px, c.p1 * area,
                                     c.p2 * area, c.disp12_max_diff_px, c.pre_filter_cap, c.uniqueness_ratio_pct,
                                     c.speckle_window_px, c.speckle_range_px, cv::StereoSGBM::MODE_SGBM_3WAY);
  cv::Mat d;
  sgbm->compute(f.left, f.right, d);
  return d;
}

void BM_BareSgbm(benchmark::State& state) {  // the baseline
  const auto& seq = Seq();
  size_t k = 0;
  const auto t0 = Clock::now();
  const double cpu0 = ProcessCpuMs();
  for (auto _ : state) benchmark::DoNotOptimize(BareSgbm(seq.frames[k++ % seq.frames.size()], StereoDepthConfig{}));
  const auto total = Clock::now() - t0;
  BaselineMs() = std::chrono::duration<double, std::milli>(total).count() / static_cast<double>(state.iterations());
  Report(state, total, cpu0);
}

void BM_DepthFrame(benchmark::State& state) {  // disparity + depth + cloud
  const auto& seq = Seq();
  size_t k = 0, points = 0;
  const auto t0 = Clock::now();
  const double cpu0 = ProcessCpuMs();
  for (auto _ : state) points += ComputeDepthFrame(seq.frames[k++ % seq.frames.size()], seq.calib, {}).cloud_cam->size();
  Report(state, Clock::now() - t0, cpu0);
  state.counters["points"] = static_cast<double>(points) / static_cast<double>(state.iterations());
}

void BM_KeyframeFeatures(benchmark::State& state) {  // ORB + bucketing + depth, per keyframe
  const auto& seq = Seq();
  const DepthFrame depth = ComputeDepthFrame(seq.frames[0], seq.calib, {});
  const auto t0 = Clock::now();
  const double cpu0 = ProcessCpuMs();
  for (auto _ : state) {
    Keyframe kf;
    ExtractKeyframeFeatures(depth.left, depth.disparity_px, seq.calib, KeyframeConfig{}, &kf);
    benchmark::DoNotOptimize(kf.keypoints.data());
  }
  Report(state, Clock::now() - t0, cpu0);
}

/// The full per-frame front end: SGM depth, simulated odometry, submap building.
void BM_FrontendFrame(benchmark::State& state) {
  const auto& seq = Seq();
  SimulatedOdometry odometry(SimulatedOdometryConfig{});
  SubmapBuilder builder(SubmapBuilderConfig{}, seq.calib);
  int64_t k = 0, keyframes = 0, submaps = 0;
  const auto t0 = Clock::now();
  const double cpu0 = ProcessCpuMs();
  for (auto _ : state) {
    // Images cycle through the rendered set; the pose keeps advancing so triggers fire as on a drive.
    StereoFrame frame = seq.frames[static_cast<size_t>(k) % seq.frames.size()];
    frame.t_ns = k * 100'000'000LL;
    const OdometryEstimate odom = odometry.Update(frame.t_ns, testing::BodyPose(0.02 * k, 0.0, 0.0));
    const SubmapFrameResult r = builder.AddFrame(ComputeDepthFrame(frame, seq.calib, {}), odom, odometry);
    keyframes += r.new_keyframe;
    submaps += r.finished != nullptr;
    ++k;
  }
  Report(state, Clock::now() - t0, cpu0);
  state.counters["keyframes_per_100_frames"] = 100.0 * keyframes / static_cast<double>(k);
  state.counters["submaps_closed"] = static_cast<double>(submaps);
}

BENCHMARK(BM_BareSgbm)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_DepthFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_KeyframeFeatures)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_FrontendFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(400);

}  // namespace
}  // namespace regolith::slam

BENCHMARK_MAIN();
