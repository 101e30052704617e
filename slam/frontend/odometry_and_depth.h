#pragma once
// One frame's odometry and SGM depth, computed concurrently. The two are independent: the
// odometry reads the images and the IMU (the VIO measures stereo depth of its own tracks by
// left–right KLT), the depth reads only the images. On two cores a frame can then cost less
// than the sum of the two: both use OpenCV's TBB parallel loops, so how much they overlap varies
// from frame to frame (`regolith bench vio` times both ways). The results are those of the two
// computed one after the other (each is deterministic and neither reads the other's state).
#include "slam/frontend/odometry.h"
#include "slam/frontend/stereo_depth.h"

namespace regolith::slam {

struct OdometryAndDepth {
  OdometryEstimate odometry;
  DepthFrame depth;
  double odometry_s = 0.0;  ///< wall time of Odometry::ProcessFrame [s]
  double depth_s = 0.0;     ///< wall time of ComputeDepthFrame [s]
};

/// Runs `odometry.ProcessFrame(frame)` on this thread and ComputeDepthFrame on a TBB task.
/// Waits for both; an exception from either is rethrown here (the odometry's first).
OdometryAndDepth ProcessOdometryAndDepth(Odometry& odometry, const StereoFrame& frame, const StereoCalibration& calib,
                                         const StereoDepthConfig& depth_config);

}  // namespace regolith::slam
