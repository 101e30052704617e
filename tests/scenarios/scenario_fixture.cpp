#include "tests/scenarios/scenario_fixture.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "slam/metrics/pose_error.h"

namespace regolith::scenarios::testing {

const SimulatedRun& GetRun(const std::string& scenario_file, bool quick, const std::string& key,
                           const SlamSettings& settings) {
  static std::map<std::string, std::unique_ptr<SimulatedRun>> cache;
  auto& slot = cache[key];
  if (slot) return *slot;
  auto run = std::make_unique<SimulatedRun>();
  run->scenario = LoadScenario(std::string(REGOLITH_SOURCE_DIR) + "/" + scenario_file, {quick});
  const auto root = std::filesystem::temp_directory_path() / ("regolith_scenario_test_" + key);
  std::filesystem::remove_all(root);
  run->dataset_dir = (root / "dataset").string();
  run->slam_dir = (root / "slam").string();
  SimulateToDataset(run->scenario, run->dataset_dir, SimulateOptions{});
  run->dataset = std::make_unique<slam::io::EurocDataset>(slam::io::EurocDataset::Open(run->dataset_dir));
  SlamSettings effective = settings;
  ApplyDatasetScenario(run->dataset_dir, &effective);
  run->slam = RunSlamOnDataset(*run->dataset, effective);
  WriteSlamOutputs(run->slam, effective, run->dataset_dir, run->slam_dir);
  slot = std::move(run);
  return *slot;
}

Eigen::Isometry3d GroundTruthAt(const slam::io::EurocDataset& dataset, int64_t t_ns) {
  const auto& gt = dataset.ground_truth();
  if (gt.empty()) throw std::runtime_error("dataset has no ground truth");
  auto after = std::lower_bound(gt.begin(), gt.end(), t_ns,
                                [](const slam::io::GroundTruthPose& p, int64_t t) { return p.t_ns < t; });
  if (after == gt.begin()) return gt.front().T_world_body;
  if (after == gt.end()) return gt.back().T_world_body;
  const auto before = after - 1;
  const double f = double(t_ns - before->t_ns) / double(after->t_ns - before->t_ns);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Quaterniond q0(before->T_world_body.rotation()), q1(after->T_world_body.rotation());
  T.linear() = q0.slerp(f, q1).toRotationMatrix();
  T.translation() = (1 - f) * before->T_world_body.translation() + f * after->T_world_body.translation();
  return T;
}

Eigen::Isometry3d TrueSubmapPose(const SimulatedRun& run, const slam::Submap& submap) {
  return slam::GravityAlignedFrame(GroundTruthAt(*run.dataset, submap.first_t_ns));
}

LoopError ErrorAgainstTruth(const SimulatedRun& run, int64_t query_id, int64_t match_id,
                            const Eigen::Isometry3d& T_query_match) {
  const auto& submaps = run.slam.pipeline->submaps();
  const Eigen::Isometry3d T_true = TrueSubmapPose(run, *submaps.at(query_id)).inverse() *
                                   TrueSubmapPose(run, *submaps.at(match_id));
  const Eigen::Isometry3d d = T_true.inverse() * T_query_match;
  return {d.translation().norm(), Eigen::AngleAxisd(d.rotation()).angle()};
}

}  // namespace regolith::scenarios::testing
