#include "scenarios/simulate.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "scenarios/adapter.h"
#include "scenarios/rover_tracks.h"
#include "scenarios/scenario_yaml.h"
#include "sim/export/depth_exr.h"
#include "sim/export/euroc_writer.h"
#include "sim/export/ground_truth.h"
#include "sim/export/kitti_writer.h"
#include "sim/export/orbslam_settings.h"
#include "sim/export/sensor_truth_writer.h"
#include "sim/export/tum_rgbd_writer.h"
#include "sim/motion/imu.h"
#include "sim/motion/terrain_follow.h"
#include "sim/motion/trajectory.h"
#include "sim/render/exposure.h"
#include "sim/render/renderer.h"
#include "slam/common/stopwatch.h"
#include "slam/frontend/stereo_depth.h"
#include "terrain/terrain.h"

namespace regolith::scenarios {
namespace {

using Clock = SteadyClock;

/// Ground truth at every IMU sample: the exact spline state and the simulated true biases.
std::vector<sim::GroundTruthState> GroundTruthStates(const sim::Trajectory& trajectory,
                                                     const std::vector<sim::ImuMeasurement>& imu) {
  std::vector<sim::GroundTruthState> states;
  states.reserve(imu.size());
  for (const auto& m : imu) {
    const sim::BodyState b = trajectory.At(m.t_ns);
    states.push_back({m.t_ns, b.T_world_body, b.v_world, m.gyro_bias, m.accel_bias, b.omega_body});
  }
  return states;
}

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

/// Body poses at kExposureSamples uniform times over an exposure centred on the frame time t_ns
/// (the frame's stamp, pose, depth and semantics are those of mid-exposure).
sim::FrameExposure ExposureAround(const sim::Trajectory& trajectory, int64_t t_ns, double exposure_s) {
  constexpr int kExposureSamples = 5;  // the blur interpolates between them (motion_blur.h)
  sim::FrameExposure e;
  e.exposure_s = exposure_s;
  for (int j = 0; j < kExposureSamples; ++j) {
    const double offset_s = exposure_s * (static_cast<double>(j) / (kExposureSamples - 1) - 0.5);
    e.T_world_body_during.push_back(trajectory.At(t_ns + std::llround(offset_s * 1e9)).T_world_body);
  }
  return e;
}

}  // namespace

sim::SensorTruth ScenarioSensorTruth(const Scenario& scenario) {
  return sim::DrawSensorTruth(scenario.sensors, scenario.rig, scenario.seed);
}

std::unique_ptr<sim::StereoRenderer> ScenarioRenderer(const Scenario& s, const terrain::Terrain& terrain,
                                                      const sim::Trajectory& trajectory, const sim::SensorTruth& sensors) {
  return std::make_unique<sim::StereoRenderer>(terrain, s.rig, s.render, sensors.true_rig,
                                               sim::motion::WheelContactsBody(s.path), WheelTracksOf(s, trajectory));
}

sim::PathConfig ScenarioPath(const Scenario& scenario) {
  sim::PathConfig path = scenario.path;
  path.vibration.seed = scenario.seed;  // the ride vibration's phases come from the scenario seed
  return path;
}

FrameSource::FrameSource(const Scenario& scenario, const sim::Trajectory& trajectory,
                         const sim::StereoRenderer& renderer, const FrameCache* cache)
    : scenario_(scenario),
      trajectory_(trajectory),
      renderer_(renderer),
      cache_(cache),
      stream_key_(cache ? StreamKey(scenario) : FrameKey{}),
      auto_exposure_(scenario.render.sensor.exposure_time_constant_s),
      faults_(scenario.faults, scenario.seed, scenario.render.sensor.gamma) {}

sim::CaptureTimes FrameSource::CaptureOf(int k, int64_t t_ns) const {
  return sim::CaptureTimesOf(scenario_.sensors.time, scenario_.seed, k, t_ns);
}

sim::StereoPair FrameSource::Render(int k, int64_t t_ns, bool* dropped) {
  const sim::CaptureTimes capture = CaptureOf(k, t_ns);  // = t_ns for both without time errors
  const Eigen::Isometry3d T_world_body = trajectory_.At(capture.left_ns).T_world_body;
  const sim::Lighting lighting = scenario_.LightingAt(t_ns * 1e-9);
  sim::RenderStageTimes settle_times;
  // The first frame settles the exposure by rendering once more: never cached (frame_cache.h).
  const bool cacheable = cache_ && auto_exposure_.exposure_s() > 0.0;
  if (auto_exposure_.exposure_s() <= 0.0) {  // the camera ran before the sequence: settled AE
    const sim::StereoPair settle = renderer_.Render(T_world_body, lighting, k);
    auto_exposure_.Update(settle.metered_exposure_s, 0.0);
    settle_times = settle.times;
  }
  sim::StereoExposure exposure;
  exposure.T_world_body_left = T_world_body;
  exposure.T_world_body_right = trajectory_.At(capture.right_ns).T_world_body;
  exposure.left = ExposureAround(trajectory_, capture.left_ns, auto_exposure_.exposure_s());
  exposure.right = ExposureAround(trajectory_, capture.right_ns, auto_exposure_.exposure_s());
  exposure.left.time_s = 1e-9 * static_cast<double>(capture.left_ns);  // the wheel tracks made before it show
  exposure.right.time_s = 1e-9 * static_cast<double>(capture.right_ns);
  const FrameKey key = cacheable ? FrameKeyOf(stream_key_, k, lighting, exposure) : FrameKey{};
  sim::StereoPair pair;
  std::optional<CachedFrame> cached = cacheable ? cache_->Load(key) : std::nullopt;
  if (cached) {
    ++cache_hits_;
    pair.left.image = cached->left;
    pair.right.image = cached->right;
    pair.exposure_s = cached->exposure_s;
    pair.metered_exposure_s = cached->metered_exposure_s;
    pair.T_world_left = exposure.T_world_body_left * renderer_.geometry().T_body_left;
    pair.T_world_right = exposure.T_world_body_right * renderer_.geometry().T_body_right;
  } else {
    pair = renderer_.Render(exposure, lighting, k);
    pair.times += settle_times;  // the settling render is part of this frame's cost
    if (cacheable) cache_->Store(key, pair);
  }
  auto_exposure_.Update(pair.metered_exposure_s, 1.0 / scenario_.camera_rate_hz);
  const double t_s = 1e-9 * static_cast<double>(t_ns);
  const bool lost = faults_.Drop(k, t_s);
  if (dropped) *dropped = lost;
  if (!lost) faults_.Apply(k, t_s, &pair);
  return pair;
}

namespace {

/// Every file and folder SimulateToDataset writes at the top of `out_dir`.
constexpr const char* kDatasetEntries[] = {
    "mav0", "kitti", "depth", "tum_rgbd", "frame_overlap.csv", "groundtruth.tum", "timestamps.txt",
    "scenario.yaml", "orbslam3_stereo_inertial.yaml"};

/// Removes what an earlier run wrote into `out_dir` (only the entries above; other files stay):
/// the KITTI PNGs are hard links of the EuRoC ones, so rewriting them in place would break the
/// links, and a shorter re-run must not leave frames of a longer earlier one behind.
void RemovePreviousDataset(const std::string& out_dir) {
  for (const char* name : kDatasetEntries) {
    const std::filesystem::path entry = std::filesystem::path(out_dir) / name;
    std::error_code ec;
    std::filesystem::remove_all(entry, ec);
    if (ec) {
      throw std::runtime_error(entry.string() + ": cannot remove the earlier run's output (" +
                               ec.message() + ")");
    }
  }
}

/// Where each rendered frame goes; null / empty members are skipped.
struct FrameSinks {
  sim::EurocWriter* euroc;
  sim::KittiWriter* kitti;
  std::string depth_dir;
  sim::FrameOverlap* overlap;
  sim::TumRgbdWriter* rgbd;              ///< with exact depth, or SGM depth when rgbd_sgm
  bool rgbd_sgm = false;
  slam::StereoCalibration calib;         ///< for SGM depth only (the rig is undistorted then)
  slam::StereoDepthConfig depth_config;  ///< for SGM depth
};

/// The depth a TUM RGB-D frame carries: the renderer's exact z-depth, or SGM's.
cv::Mat RgbdDepth(const sim::StereoPair& pair, const FrameSinks& sinks) {
  if (!sinks.rgbd_sgm) return pair.left.depth;
  const cv::Mat disparity = slam::ComputeDisparity(pair.left.image, pair.right.image, sinks.depth_config);
  return slam::DisparityToDepth(disparity, sinks.calib);
}

void WriteFrame(int64_t t_ns, const sim::StereoPair& pair, const FrameSinks& sinks,
                SimulateTimings* time) {
  auto t0 = Clock::now();
  // The images and the depth EXR are independent files: encode them concurrently.
  tbb::parallel_invoke(
      [&] {
        const auto t_images = Clock::now();
        const auto pngs = sinks.euroc->AddStereoFrame(t_ns, pair.left.image, pair.right.image);
        if (sinks.kitti) sinks.kitti->LinkStereoFrame(t_ns, pngs[0], pngs[1], pair.T_world_left);  // no re-encoding
        time->encode_images_s += SecondsSince(t_images);
      },
      [&] {
        if (!sinks.depth_dir.empty()) {
          const auto t_depth = Clock::now();
          sim::WriteDepthExr(sinks.depth_dir + "/" + std::to_string(t_ns) + ".exr", pair.left.depth);
          time->encode_depth_s += SecondsSince(t_depth);
        }
      },
      [&] {
        if (sinks.rgbd) sinks.rgbd->AddFrame(t_ns, pair.left.image, RgbdDepth(pair, sinks), pair.T_world_left);
      });
  time->write_s += SecondsSince(t0);
  if (sinks.overlap) {
    t0 = Clock::now();
    sinks.overlap->AddFrame(t_ns, pair.T_world_left, pair.left.depth, pair.left.semantic);
    time->overlap_s += SecondsSince(t0);
  }
}

}  // namespace

int FrameCount(const Scenario& s, double path_duration_s, int extra_max_frames) {
  double duration = path_duration_s;
  if (s.max_duration_s > 0.0) duration = std::min(duration, s.max_duration_s);
  int frames = static_cast<int>(std::floor(duration * s.camera_rate_hz + 1e-9)) + 1;
  if (s.max_frames > 0) frames = std::min(frames, s.max_frames);
  if (extra_max_frames > 0) frames = std::min(frames, extra_max_frames);
  return frames;
}

int64_t FrameTimeNs(const Scenario& s, int k) {
  return static_cast<int64_t>(std::llround(k * 1e9 / s.camera_rate_hz));
}

SimulateResult SimulateToDataset(const Scenario& s, const std::string& out_dir,
                                 const SimulateOptions& options,
                                 const std::function<void(int, int)>& progress) {
  const auto t_start = Clock::now();
  SimulateResult result;
  SimulateTimings& time = result.timings;
  RemovePreviousDataset(out_dir);

  auto t0 = Clock::now();
  const terrain::Terrain terrain = terrain::Generate(s.terrain);
  time.terrain_s = SecondsSince(t0);

  t0 = Clock::now();
  const sim::Trajectory trajectory(ScenarioPath(s), terrain.height);
  const int frames = FrameCount(s, trajectory.duration_s(), options.max_frames);
  const int64_t end_ns = FrameTimeNs(s, frames - 1);
  const auto t_imu = Clock::now();
  const sim::SensorTruth sensors = ScenarioSensorTruth(s);  // the true rig renders, the nominal is written
  std::vector<sim::ImuMeasurement> imu = sim::SimulateImu(trajectory, s.imu, s.seed, sensors.imu);
  while (!imu.empty() && imu.back().t_ns > end_ns) imu.pop_back();
  time.imu_s = SecondsSince(t_imu);
  std::vector<sim::GroundTruthState> truth = GroundTruthStates(trajectory, imu);  // before any IMU gap
  time.motion_s = SecondsSince(t0);

  t0 = Clock::now();
  const std::unique_ptr<sim::StereoRenderer> renderer_of = ScenarioRenderer(s, terrain, trajectory, sensors);
  const sim::StereoRenderer& renderer = *renderer_of;
  time.scene_s = SecondsSince(t0);

  t0 = Clock::now();
  sim::EurocWriter euroc(out_dir, s.rig, s.camera_rate_hz, s.imu);
  std::unique_ptr<sim::KittiWriter> kitti;
  if (options.write_kitti && s.rig.Camera().HasDistortion()) {
    // KITTI's calib.txt has no distortion model: ideal P0/P1 next to distorted images would be
    // silently wrong, so the layout is left out and the summary says why.
    result.notices.push_back("kitti/ not written: the rig has lens distortion, which KITTI's "
                             "calib.txt cannot describe (the EuRoC tree carries it)");
  } else if (options.write_kitti) {
    kitti = std::make_unique<sim::KittiWriter>(out_dir + "/kitti", s.rig);
  }
  std::unique_ptr<sim::TumRgbdWriter> rgbd;
  if (!options.rgbd_depth.empty()) {
    if (options.rgbd_depth != "exact" && options.rgbd_depth != "sgm") {
      throw std::invalid_argument("rgbd depth '" + options.rgbd_depth + "' must be exact or sgm");
    }
    rgbd = std::make_unique<sim::TumRgbdWriter>(out_dir + "/tum_rgbd", s.rig, s.camera_rate_hz);
  }
  const std::string depth_dir = out_dir + "/depth";
  if (options.write_depth) std::filesystem::create_directories(depth_dir);
  Scenario effective = s;  // the values in effect include the command line's frame cap
  if (options.max_frames > 0 && (s.max_frames == 0 || options.max_frames < s.max_frames)) {
    effective.max_frames = options.max_frames;
  }
  WriteScenarioYaml(effective, out_dir + "/scenario.yaml");
  WriteTextFile(out_dir + "/orbslam3_stereo_inertial.yaml",
                sim::OrbSlam3SettingsText(s.rig, s.camera_rate_hz, s.imu));
  if (std::round(s.camera_rate_hz) != s.camera_rate_hz) {
    result.notices.push_back("orbslam3_stereo_inertial.yaml: Camera.fps " +
                             std::to_string(std::max(1LL, std::llround(s.camera_rate_hz))) + " is the camera rate " +
                             sim::FormatExact(s.camera_rate_hz) + " Hz rounded (ORB-SLAM3 reads an integer)");
  }
  time.write_s += SecondsSince(t0);

  sim::FrameOverlap overlap(s.rig.Camera(), options.overlap);
  FrameSinks sinks{&euroc, kitti.get(), options.write_depth ? depth_dir : "",
                   options.compute_overlap ? &overlap : nullptr, rgbd.get(), options.rgbd_depth == "sgm",
                   slam::StereoCalibration{}, slam::StereoDepthConfig{}};
  if (sinks.rgbd_sgm) {  // the rectifier's maps are built only when SGM depth is asked for
    sinks.calib = ToCalibration(s.rig);
    if (const std::string why = slam::ConfigFitsCalibration(sinks.depth_config, sinks.calib); !why.empty()) {
      throw std::invalid_argument("--rgbd-depth sgm: " + why);
    }
  }
  std::vector<int64_t> frame_t_ns;
  std::vector<Eigen::Isometry3d> frame_T_world_body;
  std::vector<sim::FrameCaptureRow> captures;
  FrameSource frame_source(s, trajectory, renderer);
  imu = frame_source.FilterImu(imu);
  for (int k = 0; k < frames; ++k) {
    const int64_t t_ns = FrameTimeNs(s, k);
    const sim::BodyState body = trajectory.At(t_ns);
    t0 = Clock::now();
    bool dropped = false;
    const sim::StereoPair pair = frame_source.Render(k, t_ns, &dropped);
    time.render_s += SecondsSince(t0);
    time.render_stages += pair.times;
    if (dropped) {  // never delivered: no image file, no stamp (state_groundtruth keeps every IMU time)
      if (progress) progress(k + 1, frames);
      continue;
    }
    WriteFrame(s.start_epoch_ns + t_ns, pair, sinks, &time);
    frame_t_ns.push_back(s.start_epoch_ns + t_ns);
    frame_T_world_body.push_back(body.T_world_body);
    const sim::CaptureTimes capture = frame_source.CaptureOf(k, t_ns);
    captures.push_back({s.start_epoch_ns + t_ns, s.start_epoch_ns + capture.left_ns, s.start_epoch_ns + capture.right_ns});
    if (progress) progress(k + 1, frames);
  }

  t0 = Clock::now();
  for (auto& m : imu) m.t_ns += s.start_epoch_ns;  // every output stamp is epoch + sequence time
  for (auto& g : truth) g.t_ns += s.start_epoch_ns;
  euroc.WriteImu(imu);
  euroc.WriteGroundTruth(truth);
  const std::string truth_dir = euroc.mav0() + "/state_groundtruth_estimate0";
  WriteTextFile(truth_dir + "/calibration_truth.yaml",
                sim::CalibrationTruthYaml(sensors, s.rig, s.imu.dataset_body.T_body_imu()));
  sim::WriteFrameCaptureTimesCsv(truth_dir + "/frame_capture_times.csv", captures);
  euroc.WriteTimestamps(out_dir + "/timestamps.txt");
  sim::WriteTumTrajectory(out_dir + "/groundtruth.tum", frame_t_ns, frame_T_world_body);
  if (rgbd) rgbd->WriteGroundTruth();
  time.write_s += SecondsSince(t0);

  if (options.compute_overlap) {
    t0 = Clock::now();
    const std::vector<sim::FrameOverlapPair> pairs = overlap.ComputePairs();
    sim::WriteFrameOverlapCsv(out_dir + "/frame_overlap.csv", pairs);
    result.overlap_pairs = static_cast<int>(pairs.size());
    time.overlap_s += SecondsSince(t0);
  }
  result.frames = static_cast<int>(frame_t_ns.size());
  result.faults = frame_source.faults().tallies();
  result.imu_samples = static_cast<int>(imu.size());
  result.sequence_duration_s = end_ns * 1e-9;
  time.total_s = SecondsSince(t_start);
  return result;
}

}  // namespace regolith::scenarios
