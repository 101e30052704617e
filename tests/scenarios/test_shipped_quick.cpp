// Every shipped scenario really simulates in its --quick CI form: a few frames are rendered,
// written and read back by the SLAM side's EuRoC reader with images of the rig's size.
#include <gtest/gtest.h>

#include <filesystem>

#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "slam/io/euroc_reader.h"

namespace regolith::scenarios {
namespace {

class ShippedQuick : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedQuick, SimulatesAndReadsBack) {
  const std::string file = std::string(REGOLITH_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml";
  const Scenario s = LoadScenario(file, {/*quick=*/true});
  const std::string dir = (std::filesystem::temp_directory_path() / ("regolith_quick_" + GetParam())).string();
  std::filesystem::remove_all(dir);
  SimulateOptions options;
  options.max_frames = 3;
  const SimulateResult r = SimulateToDataset(s, dir, options);
  EXPECT_EQ(r.frames, 3) << GetParam();
  const auto dataset = slam::io::EurocDataset::Open(dir);
  ASSERT_EQ(dataset.size(), 3u) << GetParam();
  const slam::StereoFrame f = dataset.LoadFrame(2);
  EXPECT_EQ(f.left.cols, s.rig.width) << GetParam();
  EXPECT_EQ(f.left.rows, s.rig.height) << GetParam();
  double min_grey = 0, max_grey = 0;
  cv::minMaxLoc(f.left, &min_grey, &max_grey);
  EXPECT_GT(max_grey - min_grey, 50) << GetParam() << ": the image must show texture, not a flat field";
  EXPECT_GT(dataset.imu().size(), 10u) << GetParam();
  EXPECT_TRUE(dataset.has_ground_truth()) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedQuick,
                         ::testing::Values("demo_drive", "lab", "lab_long", "lab_corridor", "etna", "revisit"));

}  // namespace
}  // namespace regolith::scenarios
