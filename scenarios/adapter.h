#pragma once
// The one sim -> slam adapter (DESIGN.md §2): fills the SLAM core's plain input types from the
// simulator, exactly as a ROS node would on the rover. Nothing else converts between the two.
#include <vector>

#include "sim/motion/imu.h"
#include "sim/motion/trajectory.h"
#include "sim/render/camera.h"
#include "sim/render/renderer.h"
#include "slam/common/types.h"

namespace regolith::scenarios {

slam::StereoCalibration ToCalibration(const sim::StereoRigConfig& rig);
slam::StereoFrame ToStereoFrame(int64_t t_ns, const sim::StereoPair& pair);
slam::ImuSample ToImuSample(const sim::ImuMeasurement& m);
std::vector<slam::ImuSample> ToImuSamples(const std::vector<sim::ImuMeasurement>& measurements);

}  // namespace regolith::scenarios
