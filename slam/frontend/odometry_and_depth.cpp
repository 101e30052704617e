#include "slam/frontend/odometry_and_depth.h"

#include <tbb/task_group.h>

#include <exception>

#include "slam/common/stopwatch.h"

namespace regolith::slam {

OdometryAndDepth ProcessOdometryAndDepth(Odometry& odometry, const StereoFrame& frame, const StereoCalibration& calib,
                                         const StereoDepthConfig& depth_config) {
  OdometryAndDepth out;
  tbb::task_group depth_task;
  depth_task.run([&] {
    const auto t0 = SteadyClock::now();
    out.depth = ComputeDepthFrame(frame, calib, depth_config);
    out.depth_s = SecondsSince(t0);
  });
  std::exception_ptr odometry_error;
  try {
    const auto t0 = SteadyClock::now();
    out.odometry = odometry.ProcessFrame(frame);
    out.odometry_s = SecondsSince(t0);
  } catch (...) {
    odometry_error = std::current_exception();
  }
  std::exception_ptr depth_error;
  try {
    depth_task.wait();  // rethrows the depth task's exception, if any
  } catch (...) {
    depth_error = std::current_exception();
  }
  if (odometry_error) std::rethrow_exception(odometry_error);
  if (depth_error) std::rethrow_exception(depth_error);
  return out;
}

}  // namespace regolith::slam
