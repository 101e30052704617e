#pragma once
// SLAM on a dataset folder (the `regolith slam` command and the scenario tests): EuRoC/ASL
// reader -> odometry -> slam::Pipeline, and the run's outputs on disk.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/slam_config_yaml.h"
#include "slam/io/euroc_reader.h"
#include "slam/io/output_writers.h"
#include "slam/pipeline/pipeline.h"

namespace regolith::scenarios {

struct SlamRunResult {
  std::unique_ptr<slam::Pipeline> pipeline;
  std::vector<slam::io::StampedPose> odometry;  ///< raw odometry of every processed frame
  int frames = 0;                               ///< frames given to the pipeline
  int skipped = 0;                              ///< frames the pipeline rejected
  double wall_s = 0.0;                          ///< wall-clock time of the run [s]
  std::vector<std::string> warnings;            ///< dataset problems the run went on despite
};

/// Applies what a dataset written by `regolith simulate` says about SLAM: DIR/scenario.yaml's
/// `seed` seeds the simulated odometry drift (so sweep variants and scenarios differ), then its
/// `slam:` block overrides. No scenario.yaml (a recorded dataset): nothing changes. Throws
/// naming the file for malformed YAML or bad values.
void ApplyDatasetScenario(const std::string& dataset_dir, SlamSettings* settings);

/// The odometry named in the settings; throws for one that is not available. `dataset`
/// provides the ground truth SimulatedOdometry needs.
std::unique_ptr<slam::Odometry> MakeOdometry(const SlamSettings& settings, const slam::io::EurocDataset& dataset);

/// Runs the pipeline over the first `max_frames` frames (0 = all), IMU interleaved by time.
/// `progress(done, total)` after every frame.
SlamRunResult RunSlamOnDataset(const slam::io::EurocDataset& dataset, const SlamSettings& settings,
                               int max_frames = 0, const std::function<void(int, int)>& progress = {});

/// Writes one back end's trajectory.tum, odometry.tum, submaps.csv, constraints.csv, map.ply,
/// graph.g2o and `config` as config.yaml into out_dir (created).
void WriteBackEndOutputs(const slam::BackEnd& back_end, const std::vector<slam::TimedPose>& trajectory,
                         const std::vector<slam::io::StampedPose>& odometry, const YAML::Node& config,
                         const std::string& out_dir);
/// The config.yaml of a run: its source (dataset folder or scenario), odometry, vocabulary and
/// every SLAM setting in effect.
YAML::Node EffectiveConfigYaml(const SlamSettings& settings, const std::string& source, const std::string& odometry_name);
/// Writes trajectory.tum, submaps.csv, constraints.csv, map.ply, graph.g2o and config.yaml.
void WriteSlamOutputs(const SlamRunResult& run, const SlamSettings& settings, const std::string& dataset_dir,
                      const std::string& out_dir);

}  // namespace regolith::scenarios
