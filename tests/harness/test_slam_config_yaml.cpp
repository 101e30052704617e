#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "scenarios/slam_config_yaml.h"
#include "scenarios/yaml_reader.h"

namespace regolith::scenarios {
namespace {

std::string ErrorOf(const std::string& yaml) {
  SlamSettings s;
  try {
    ApplySlamOverrides(YAML::Load(yaml), "slam.yaml", &s);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(SlamConfigYaml, OverridesApplyWithUnitsAndTheRestKeepsDefaults) {
  SlamSettings s;
  ApplySlamOverrides(YAML::Load("{matching: none, submap: {max_path_m: 3, keyframe_rotation_deg: 5,"
                                " keyframe: {grid_cols: 4}}, candidates: {min_score: 0.4}}"),
                     "slam.yaml", &s);
  EXPECT_DOUBLE_EQ(s.pipeline.submap.max_path_m, 3.0);
  EXPECT_NEAR(s.pipeline.submap.keyframe_rotation_rad, 5.0 * M_PI / 180.0, 1e-12) << "degrees at the edge";
  EXPECT_EQ(s.pipeline.submap.keyframe.grid_cols, 4);
  EXPECT_DOUBLE_EQ(s.pipeline.candidates.min_score, 0.4);
  EXPECT_DOUBLE_EQ(s.pipeline.depth.max_range_m, slam::StereoDepthConfig{}.max_range_m) << "untouched default";
}

TEST(SlamConfigYaml, WrittenSettingsReadBackToTheSameValues) {
  SlamSettings original;
  original.pipeline.submap.max_path_m = 4.5;
  original.pipeline.submap.max_rotation_sigma_rad = 0.05;
  original.simulated_odometry.seed = 99;
  original.pipeline.graph.cauchy_scale = 3.0;
  SlamSettings back;
  ApplySlamOverrides(SlamSettingsToYaml(original), "config.yaml", &back);
  EXPECT_DOUBLE_EQ(back.pipeline.submap.max_path_m, 4.5);
  EXPECT_NEAR(back.pipeline.submap.max_rotation_sigma_rad, 0.05, 1e-12);
  EXPECT_EQ(back.simulated_odometry.seed, 99u);
  EXPECT_DOUBLE_EQ(back.pipeline.graph.cauchy_scale, 3.0);
  EXPECT_EQ(YAML::Dump(SlamSettingsToYaml(back)), YAML::Dump(SlamSettingsToYaml(original)));
}

TEST(SlamConfigYaml, BadValuesNameFileLineAndKey) {
  EXPECT_NE(ErrorOf("submap:\n  max_path_m: -1\n").find("slam.yaml:2: slam.submap.max_path_m: -1 must be > 0"),
            std::string::npos)
      << ErrorOf("submap:\n  max_path_m: -1\n");
  EXPECT_NE(ErrorOf("{submap: {max_path: 3}}").find("slam.submap.max_path: unknown key"), std::string::npos)
      << ErrorOf("{submap: {max_path: 3}}");
  EXPECT_NE(ErrorOf("{matching: magic}").find("'magic' is not one of none, 3d, kf, both"), std::string::npos);
  EXPECT_NE(ErrorOf("{odometry: wheels}").find("slam.odometry"), std::string::npos);
  EXPECT_NE(ErrorOf("{depth: {max_range_m: fast}}").find("slam.depth.max_range_m"), std::string::npos)
      << ErrorOf("{depth: {max_range_m: fast}}");
}

TEST(SlamConfigYaml, MissingAndMalformedFilesAreNamed) {
  EXPECT_THROW(ReadSlamSettingsFile("/nonexistent/slam.yaml"), ScenarioError);
  const std::string path = ::testing::TempDir() + "/malformed_slam.yaml";
  std::ofstream(path) << "submap: {max_path_m: [1\n";
  try {
    ReadSlamSettingsFile(path);
    FAIL() << "malformed YAML must throw";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace regolith::scenarios
