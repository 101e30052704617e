// ProcessOdometryAndDepth: the concurrent odometry + SGM depth step of FrontEnd gives exactly
// what the two give one after the other, and passes on either one's exception.
#include "slam/frontend/odometry_and_depth.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/slam/frontend/synthetic_stereo.h"

namespace regolith::slam {
namespace {

// Deterministic odometry: the pose follows the frame time; it throws on request.
class ClockOdometry : public Odometry {
 public:
  bool throw_next = false;
  int frames = 0;
  std::string Name() const override { return "clock"; }
  void ProcessImu(const ImuSample&) override {}
  OdometryEstimate ProcessFrame(const StereoFrame& frame) override {
    if (throw_next) throw std::runtime_error("clock odometry: asked to fail");
    ++frames;
    OdometryEstimate e;
    e.valid = true;
    e.t_ns = frame.t_ns;
    e.T_odom_body.translation() = Eigen::Vector3d(1e-9 * static_cast<double>(frame.t_ns), 0.5, 0.0);
    e.cov = Matrix6d::Identity() * 1e-4 * frames;
    return e;
  }
  OdometryMotion MotionSince(int64_t) const override { return {}; }
};

StereoFrame Frame(const StereoCalibration& calib) {
  testing::TexturedPlane plane;
  plane.n = Eigen::Vector3d(0.0, 0.0, 1.0);
  plane.c = 2.5;  // fronto-parallel, 2.5 m in front of the camera at the origin
  plane.texture = testing::MakeTexture(256, 7);
  StereoFrame frame = testing::RenderStereo(plane, Eigen::Isometry3d::Identity(), calib, 1.0, 3);
  frame.t_ns = 2'000'000'000;
  return frame;
}

TEST(OdometryAndDepth, EqualsOdometryThenDepthOneAfterTheOther) {
  const StereoCalibration calib = testing::MakeCalibration(0.5);
  const StereoFrame frame = Frame(calib);
  const StereoDepthConfig config;
  ClockOdometry odometry;
  const OdometryAndDepth step = ProcessOdometryAndDepth(odometry, frame, calib, config);
  ClockOdometry reference_odometry;
  const OdometryEstimate expected = reference_odometry.ProcessFrame(frame);
  const DepthFrame expected_depth = ComputeDepthFrame(frame, calib, config);

  EXPECT_EQ(odometry.frames, 1) << "the odometry runs once per call";
  ASSERT_TRUE(step.odometry.valid);
  EXPECT_EQ(step.odometry.t_ns, expected.t_ns);
  EXPECT_TRUE(step.odometry.T_odom_body.isApprox(expected.T_odom_body, 0.0));
  EXPECT_TRUE(step.odometry.cov.isApprox(expected.cov, 0.0));
  EXPECT_EQ(step.depth.t_ns, frame.t_ns);
  ASSERT_EQ(step.depth.disparity_px.size(), expected_depth.disparity_px.size());
  EXPECT_EQ(cv::norm(step.depth.disparity_px, expected_depth.disparity_px, cv::NORM_INF), 0.0);
  ASSERT_TRUE(step.depth.cloud_cam && expected_depth.cloud_cam);
  ASSERT_GT(expected_depth.cloud_cam->size(), 1000u) << "the plane gives a dense cloud";
  ASSERT_EQ(step.depth.cloud_cam->size(), expected_depth.cloud_cam->size());
  for (size_t i = 0; i < expected_depth.cloud_cam->size(); i += 97)
    EXPECT_EQ(step.depth.cloud_cam->points[i].z, expected_depth.cloud_cam->points[i].z) << "point " << i;
  EXPECT_GE(step.odometry_s, 0.0);
  EXPECT_GT(step.depth_s, 0.0) << "the depth task's wall time is measured";
}

TEST(OdometryAndDepth, PassesOnTheOdometrysException) {
  const StereoCalibration calib = testing::MakeCalibration(0.5);
  ClockOdometry odometry;
  odometry.throw_next = true;
  EXPECT_THROW(ProcessOdometryAndDepth(odometry, Frame(calib), calib, StereoDepthConfig{}), std::runtime_error);
}

TEST(OdometryAndDepth, PassesOnTheDepthsException) {
  const StereoCalibration calib = testing::MakeCalibration(0.5);
  StereoDepthConfig bad;
  bad.num_disparities_px = 20;  // not a multiple of 16: ComputeDisparity throws
  ClockOdometry odometry;
  EXPECT_THROW(ProcessOdometryAndDepth(odometry, Frame(calib), calib, bad), std::invalid_argument);
  EXPECT_EQ(odometry.frames, 1) << "the odometry still ran";
  odometry.throw_next = true;
  EXPECT_THROW(ProcessOdometryAndDepth(odometry, Frame(calib), calib, bad), std::runtime_error)
      << "both fail: the odometry's exception is the one passed on";
}

}  // namespace
}  // namespace regolith::slam
