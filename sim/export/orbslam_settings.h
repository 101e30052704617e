#pragma once
// An ORB-SLAM3 (settings file version 1.0) stereo-inertial settings file for the rig and IMU,
// so that `stereo_inertial_euroc VOC DIR/orbslam3_stereo_inertial.yaml DIR DIR/timestamps.txt`
// runs on a simulated dataset as it is.
#include <string>

#include "sim/motion/imu.h"
#include "sim/render/camera.h"

namespace regolith::sim {

std::string OrbSlam3SettingsText(const StereoRigConfig& rig, double camera_rate_hz, const ImuConfig& imu);

}  // namespace regolith::sim
