#pragma once
// The one sim -> slam adapter (DESIGN.md §2): fills the SLAM core's plain input types from the
// simulator, exactly as a ROS node would on the rover. Nothing else converts between the two.
// A rig with lens distortion renders distorted images; they are rectified here through the
// same slam::io::StereoRectifier the EuRoC reader uses, so both paths give the core one input.
#include <vector>

#include "sim/motion/imu.h"
#include "sim/motion/trajectory.h"
#include "sim/render/camera.h"
#include "sim/render/renderer.h"
#include "slam/common/types.h"
#include "slam/io/stereo_rectification.h"

namespace regolith::scenarios {

/// Raw camera `cam` (0 = left) of the rig, as the EuRoC writer describes it in sensor.yaml.
slam::io::EurocCamera ToRawCamera(const sim::StereoRigConfig& rig, int cam);
/// The rig's rectifier (body = IMU frame at the body origin, as in the simulator).
slam::io::StereoRectifier ToRectifier(const sim::StereoRigConfig& rig);
/// The rectified calibration: ToRectifier(rig).calibration().
slam::StereoCalibration ToCalibration(const sim::StereoRigConfig& rig);
/// The rendered pair, rectified by `rectifier` (unchanged for an undistorted rig).
slam::StereoFrame ToStereoFrame(int64_t t_ns, const sim::StereoPair& pair, const slam::io::StereoRectifier& rectifier);
slam::ImuSample ToImuSample(const sim::ImuMeasurement& m);
std::vector<slam::ImuSample> ToImuSamples(const std::vector<sim::ImuMeasurement>& measurements);

}  // namespace regolith::scenarios
