#pragma once
// Scenario -> synthetic stereo-inertial dataset on disk (issue 3): terrain, trajectory, IMU,
// rendering per camera frame with the lighting of the current pass, and every export layout
// (EuRoC/ASL, KITTI, TUM, depth EXR, frame overlap, scenario.yaml with the values in effect).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/frame_cache.h"
#include "scenarios/scenario.h"
#include "sim/export/frame_overlap.h"
#include "sim/faults/fault_injector.h"
#include "sim/motion/trajectory.h"
#include "sim/render/exposure.h"
#include "sim/render/renderer.h"
#include "sim/sensors/sensor_truth.h"

namespace regolith::scenarios {

struct SimulateOptions {
  int max_frames = 0;              ///< extra cap on stereo frames (0 = the scenario's own limits) [-]
  bool write_kitti = true;         ///< also write DIR/kitti/ (skipped with a notice if distorted)
  bool write_depth = true;         ///< write DIR/depth/<t_ns>.exr
  bool compute_overlap = true;     ///< write DIR/frame_overlap.csv
  /// DIR/tum_rgbd/ (TUM RGB-D layout, sim/export/tum_rgbd_writer.h) with the depth of: "" = not
  /// written, "exact" = the renderer's z-depth, "sgm" = the SLAM core's SGM depth (default
  /// StereoDepthConfig) from the stereo pair, as an RGB-D system on the rover would get it.
  std::string rgbd_depth;
  sim::FrameOverlapConfig overlap;
};

/// Wall-clock seconds per stage (measured, for reports; never asserted).
struct SimulateTimings {
  double terrain_s = 0.0;   ///< terrain::Generate
  double scene_s = 0.0;     ///< renderer construction (Embree scene build)
  double motion_s = 0.0;    ///< trajectory + IMU (ground-truth states are timed as writing)
  double imu_s = 0.0;       ///< of motion_s: the IMU simulation alone
  double render_s = 0.0;    ///< StereoRenderer::Render over all frames
  sim::RenderStageTimes render_stages;  ///< render_s split by stage (sums over all frames)
  double write_s = 0.0;     ///< PNG/EXR/CSV/YAML writing
  double encode_images_s = 0.0;  ///< of write_s: PNG encoding + writing of both images (concurrent with depth)
  double encode_depth_s = 0.0;   ///< of write_s: depth EXR encoding + writing
  double overlap_s = 0.0;   ///< frame_overlap.csv computation
  double total_s = 0.0;
};

struct SimulateResult {
  int frames = 0;                  ///< stereo frames written
  int imu_samples = 0;
  double sequence_duration_s = 0.0;  ///< time of the last frame [s]
  int overlap_pairs = 0;           ///< rows of frame_overlap.csv
  std::vector<std::string> notices;  ///< what was asked for but left out, and why (for the summary)
  std::vector<sim::FaultTally> faults;  ///< per scenario fault, what it did (in the order of scenario.faults)
  SimulateTimings timings;
  double RealTimeFactor() const { return timings.total_s > 0 ? sequence_duration_s / timings.total_s : 0.0; }
};

/// Frames a scenario yields: every 1/rate_hz over the path (or max_duration_s), capped by
/// max_frames of the scenario and of `extra_max_frames` (0 = no cap).
int FrameCount(const Scenario& scenario, double path_duration_s, int extra_max_frames);
/// Timestamp of camera frame k [ns].
int64_t FrameTimeNs(const Scenario& scenario, int k);

/// The scenario's path with the ride vibration seeded from the scenario seed. Every consumer of
/// a scenario's motion (`regolith simulate`, `regolith run`) builds its trajectory from this.
sim::PathConfig ScenarioPath(const Scenario& scenario);

/// The scenario's sensor errors (`sensors:`), drawn from its seed: the true rig that renders, the
/// IMU's errors, the time errors. The nominal rig is `scenario.rig`, what every consumer is given.
sim::SensorTruth ScenarioSensorTruth(const Scenario& scenario);

/// The renderer of a scenario: its terrain seen through the true rig, with the rover's body on
/// the path's footprint and the drive's wheel tracks (render.rover). The one construction that
/// `regolith simulate`, `regolith run` and the benches share.
std::unique_ptr<sim::StereoRenderer> ScenarioRenderer(const Scenario& scenario, const terrain::Terrain& terrain,
                                                      const sim::Trajectory& trajectory, const sim::SensorTruth& sensors);

/// Renders a scenario's camera frames in order, as the camera would: auto exposure settled on
/// the first frame and updated frame to frame, each frame integrated over its exposure (motion
/// blur). The one rendering path of `regolith simulate` (to files) and `regolith run` (in
/// memory), so that both see identical images and the same injected faults (scenario.faults).
class FrameSource {
 public:
  /// With a frame cache (frame_cache.h), frames found there are read instead of rendered and
  /// rendered ones are stored (before faults are applied); such pairs carry the images and exposure
  /// only (no depth, semantics or stage times), so only `regolith run`, which feeds the SLAM
  /// images, passes one.
  FrameSource(const Scenario& scenario, const sim::Trajectory& trajectory, const sim::StereoRenderer& renderer,
              const FrameCache* cache = nullptr);
  /// Frame k (k = 0, 1, ... in order) stamped t_ns, under the lighting of that time, exposed at
  /// CaptureOf(k, t_ns) (the stamp plus the scenario's time errors; the right camera skewed),
  /// with the scenario's image faults applied. `*dropped` (if given) says whether a drop_frames
  /// fault keeps the frame from being delivered (the camera still ran: exposure follows it).
  sim::StereoPair Render(int k, int64_t t_ns, bool* dropped = nullptr);
  /// When frame k stamped t_ns was exposed by each camera (IMU clock, sequence time) [ns].
  sim::CaptureTimes CaptureOf(int k, int64_t t_ns) const;
  int cache_hits() const { return cache_hits_; }  ///< frames read from the cache so far
  /// The scenario's IMU stream (sequence times) without the samples of its imu_gap faults.
  std::vector<sim::ImuMeasurement> FilterImu(const std::vector<sim::ImuMeasurement>& imu) { return faults_.FilterImu(imu); }
  /// The faults and what each did so far.
  const sim::FaultInjector& faults() const { return faults_; }

 private:
  const Scenario& scenario_;
  const sim::Trajectory& trajectory_;
  const sim::StereoRenderer& renderer_;
  const FrameCache* cache_;
  FrameKey stream_key_;
  sim::AutoExposure auto_exposure_;
  int cache_hits_ = 0;
  sim::FaultInjector faults_;
};

/// Simulates `scenario` into `out_dir`; `progress(done, total)` is called after every frame.
/// What an earlier run wrote there (mav0/, kitti/, depth/, tum_rgbd/ and the top-level dataset files) is
/// removed first; any other file in `out_dir` is left alone.
/// Throws std::exception with a one-line message on any failure.
SimulateResult SimulateToDataset(const Scenario& scenario, const std::string& out_dir,
                                 const SimulateOptions& options,
                                 const std::function<void(int, int)>& progress = {});

}  // namespace regolith::scenarios
