// Issue 13: a stereo config that does not fit the calibration (num_disparities_px ≥ the image
// width on a small rig) is refused by the Pipeline constructor with a one-line reason, instead of
// a cv::Exception escaping StereoSGBM at the first frame.
#include <gtest/gtest.h>

#include "slam/frontend/simulated_odometry.h"
#include "slam/pipeline/pipeline.h"

namespace regolith::slam {
namespace {

StereoCalibration SmallRig(int width) {
  StereoCalibration calib;
  calib.width = width;
  calib.height = 48;
  calib.K << 50, 0, 0.5 * (width - 1), 0, 50, 23.5, 0, 0, 1;
  calib.baseline_m = 0.1;
  return calib;
}

TEST(PipelineDepthFit, TooManyDisparitiesForTheImageWidthIsRefusedWithTheReason) {
  PipelineConfig config;
  config.depth.num_disparities_px = 64;
  try {
    Pipeline pipeline(config, SmallRig(64), std::make_unique<SimulatedOdometry>(SimulatedOdometryConfig{}));
    FAIL() << "64 disparities on a 64 px wide image must be refused";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("num_disparities_px"), std::string::npos) << what;
    EXPECT_NE(what.find("image width 64"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
  EXPECT_NO_THROW(Pipeline(config, SmallRig(96), std::make_unique<SimulatedOdometry>(SimulatedOdometryConfig{})));
}

TEST(PipelineDepthFit, NoOpenCvExceptionLeavesTheDepthStage) {
  // Bypassing the constructor check, SGBM itself fails: the stage turns it into its own error.
  StereoDepthConfig config;
  config.num_disparities_px = 64;
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(50));
  try {
    ComputeDisparity(image, image, config);
  } catch (const cv::Exception& e) {
    FAIL() << "cv::Exception escaped: " << e.what();
  } catch (const std::exception&) {
  }
  EXPECT_FALSE(ConfigFitsCalibration(config, SmallRig(64)).empty());
  EXPECT_TRUE(ConfigFitsCalibration(config, SmallRig(96)).empty());
}

}  // namespace
}  // namespace regolith::slam
