// Quick etna with the field sensor profile and the VIO (issue 33): the file's quick form with
// `--sensors field --odometry vio`, the rover's shadow in its images, end to end in memory,
// checked against its own expectations (the ideal form's recall floors are not met with field
// sensors: 3d recalled 2 of 6 pairs, measured 2026-12-25, docs/field_sensors.md). What must hold
// with field sensors: no false loop constraint in any modality, 3D+KF closes at least half of
// the loops, the VIO never loses track and drifts less than 1 % over 10 m.
#include <gtest/gtest.h>

#include <cstdio>

#include "scenarios/expect.h"
#include "scenarios/run_report.h"
#include "scenarios/scenario_yaml.h"

namespace regolith::scenarios {
namespace {

TEST(RunQuickField, EtnaWithFieldSensorsAndTheVioMeetsItsOwnExpectations) {
  LoadOptions options;
  options.quick = true;
  options.sensors_profile = "field";
  Scenario s = LoadScenario(std::string(REGOLITH_SOURCE_DIR) + "/scenarios/etna.yaml", options);
  ASSERT_EQ(s.sensors.profile, sim::SensorProfile::kField);
  ASSERT_TRUE(s.render.rover.shadow) << "etna's quick form renders the rover's shadow";
  s.expect = YAML::Load(
      "{3d: {loop_precision: 1.0}, kf: {loop_precision: 1.0}, both: {loop_precision: 1.0, loop_recall_min: 0.5}}");
  const SlamSettings settings = ScenarioSlamSettings(s, "vio");
  const ScenarioRunResult run =
      RunScenario(s, settings, {slam::MatchingStrategy::kNone, slam::MatchingStrategy::k3d,
                                slam::MatchingStrategy::kKf, slam::MatchingStrategy::kBoth});
  slam::LoopTruthConfig truth;
  truth.min_separation = settings.pipeline.candidates.min_separation;
  const RunEvaluation evaluation = EvaluateRun(run, truth);
  const ExpectResult expect = CheckExpectations(s, evaluation);
  const nlohmann::json report = RunReportJson(s, run, evaluation, expect, "test");
  const OdometryAccuracy& odo = evaluation.odometry;
  std::printf("[ measured ] etna quick, field sensors, VIO: %d frames, %zu losses, drift %.2f %% over 10 m, yaw %.4f deg/m, "
              "NEES %.1f\n%s\n%s",
              run.frames, run.losses.size(), odo.drift_10m.translation_percent, odo.drift_10m.yaw_deg_per_m,
              odo.nees.mean, PaperTableMarkdown(report).c_str(), LoopTableMarkdown(report).c_str());
  ASSERT_GE(expect.checks.size(), 4u);
  for (const auto& c : expect.checks) EXPECT_TRUE(c.passed) << c.message;
  for (const auto& st : evaluation.strategies) EXPECT_EQ(st.loops.at("all").false_constraints, 0) << st.strategy;
  EXPECT_TRUE(run.losses.empty()) << "the VIO lost track " << run.losses.size() << " times";
  EXPECT_EQ(static_cast<int>(run.odometry.size()), run.frames - run.skipped) << "every frame tracked";
  EXPECT_LT(odo.drift_10m.translation_percent, 1.0) << "measured 0.51 %";
  EXPECT_LT(odo.tilt_rmse_deg, 0.5) << "measured 0.11°";
}

}  // namespace
}  // namespace regolith::scenarios
