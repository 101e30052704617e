#include "sim/export/orbslam_settings.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/export/ground_truth.h"

namespace regolith::sim {
namespace {

/// OpenCV's !!opencv-matrix block of a 4x4 transform, row-major.
std::string OpenCvMatrix(const std::string& name, const Eigen::Isometry3d& T) {
  std::ostringstream s;
  s << name << ": !!opencv-matrix\n  rows: 4\n  cols: 4\n  dt: f\n  data: [";
  for (int i = 0; i < 16; ++i) s << FormatExact(T.matrix()(i / 4, i % 4)) << (i == 15 ? "]\n" : ", ");
  return s.str();
}

}  // namespace

std::string OrbSlam3FpsLine(double camera_rate_hz) {
  // ORB-SLAM3 reads Camera.fps with `(int)node` after checking isInt(): 7.5 aborts it.
  const long long fps = std::max(1LL, std::llround(camera_rate_hz));
  std::ostringstream s;
  s << "Camera.fps: " << fps << "\n";
  if (static_cast<double>(fps) != camera_rate_hz) {
    s << "# the camera runs at " << FormatExact(camera_rate_hz)
      << " Hz; ORB-SLAM3 reads Camera.fps as an integer, so it is rounded\n";
  }
  return s.str();
}

std::string OrbSlam3SettingsText(const StereoRigConfig& rig, double camera_rate_hz, const ImuConfig& imu) {
  const PinholeCamera k = rig.Camera();
  std::ostringstream s;
  s << "%YAML:1.0\n# ORB-SLAM3 settings for a regolith simulated dataset ("
    << (k.HasDistortion() ? "stereo with radial-tangential distortion" : "rectified stereo") << " + IMU).\n"
    << "File.version: \"1.0\"\nCamera.type: \"PinHole\"\n";
  for (const char* cam : {"Camera1", "Camera2"}) {
    s << cam << ".fx: " << FormatExact(k.fx) << "\n" << cam << ".fy: " << FormatExact(k.fy) << "\n"
      << cam << ".cx: " << FormatExact(k.cx) << "\n" << cam << ".cy: " << FormatExact(k.cy) << "\n"
      << cam << ".k1: " << FormatExact(k.k1) << "\n" << cam << ".k2: " << FormatExact(k.k2) << "\n"
      << cam << ".p1: " << FormatExact(k.p1) << "\n" << cam << ".p2: " << FormatExact(k.p2) << "\n";
  }
  s << "Camera.width: " << k.width << "\nCamera.height: " << k.height << "\n"
    << OrbSlam3FpsLine(camera_rate_hz) << "Camera.RGB: 0\n"
    << "Stereo.ThDepth: 60.0\n"
    // T_c1_c2 maps right-camera points into the left camera.
    << OpenCvMatrix("Stereo.T_c1_c2", rig.T_right_left().inverse())
    << OpenCvMatrix("IMU.T_b_c1", rig.T_body_left())
    << "IMU.NoiseGyro: " << FormatExact(imu.gyro_noise_density) << "\n"
    << "IMU.NoiseAcc: " << FormatExact(imu.accel_noise_density) << "\n"
    << "IMU.GyroWalk: " << FormatExact(imu.gyro_random_walk) << "\n"
    << "IMU.AccWalk: " << FormatExact(imu.accel_random_walk) << "\n"
    << "IMU.Frequency: " << FormatExact(imu.rate_hz) << "\n"
    << "ORBextractor.nFeatures: 1200\nORBextractor.scaleFactor: 1.2\nORBextractor.nLevels: 8\n"
    << "ORBextractor.iniThFAST: 20\nORBextractor.minThFAST: 7\n"
    << "Viewer.KeyFrameSize: 0.05\nViewer.KeyFrameLineWidth: 1.0\nViewer.GraphLineWidth: 0.9\n"
    << "Viewer.PointSize: 2.0\nViewer.CameraSize: 0.08\nViewer.CameraLineWidth: 3.0\n"
    << "Viewer.ViewpointX: 0.0\nViewer.ViewpointY: -0.7\nViewer.ViewpointZ: -1.8\nViewer.ViewpointF: 500.0\n";
  return s.str();
}

}  // namespace regolith::sim
