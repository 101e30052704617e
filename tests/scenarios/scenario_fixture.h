#pragma once
// Simulates a scenario once per test binary and runs SLAM on it, so that several scenario
// tests can check the same run against its exact ground truth.
#include <string>

#include "scenarios/dataset_slam.h"
#include "scenarios/scenario.h"

namespace regolith::scenarios::testing {

struct SimulatedRun {
  Scenario scenario;
  std::string dataset_dir;
  std::string slam_dir;
  std::unique_ptr<slam::io::EurocDataset> dataset;
  SlamRunResult slam;
};

/// The run of `scenario_file` (relative to the repo root) with the given SLAM settings,
/// simulated into a fresh temporary folder on first use and cached by key.
const SimulatedRun& GetRun(const std::string& scenario_file, bool quick, const std::string& key,
                           const SlamSettings& settings);

/// Ground-truth body pose at t_ns (linear/slerp between the two neighbours).
Eigen::Isometry3d GroundTruthAt(const slam::io::EurocDataset& dataset, int64_t t_ns);

/// The submap frame of the ground truth: the body pose at the submap's first frame, gravity
/// aligned (z up, x = body x made horizontal), as SubmapBuilder defines it.
Eigen::Isometry3d TrueSubmapPose(const SimulatedRun& run, const slam::Submap& submap);

struct LoopError {
  double trans_m, rot_rad;
};
/// Error of a loop constraint T_query_match against the true relative pose of the two submaps.
LoopError ErrorAgainstTruth(const SimulatedRun& run, int64_t query_id, int64_t match_id,
                            const Eigen::Isometry3d& T_query_match);

}  // namespace regolith::scenarios::testing
