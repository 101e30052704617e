#pragma once
// An ORB-SLAM3 (settings file version 1.0) stereo-inertial settings file for the rig and IMU,
// so that `stereo_inertial_euroc VOC DIR/orbslam3_stereo_inertial.yaml DIR DIR/timestamps.txt`
// runs on a simulated dataset as it is.
#include <string>

#include "sim/motion/imu.h"
#include "sim/render/camera.h"

namespace regolith::sim {

/// "Camera.fps: N\n" with N the rate rounded to an integer (ORB-SLAM3 reads an int and aborts on
/// 7.5), plus a comment line giving the true rate when it is not a whole number of Hz.
std::string OrbSlam3FpsLine(double camera_rate_hz);
std::string OrbSlam3SettingsText(const StereoRigConfig& rig, double camera_rate_hz, const ImuConfig& imu);

}  // namespace regolith::sim
