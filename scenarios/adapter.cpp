#include "scenarios/adapter.h"

namespace regolith::scenarios {

slam::StereoCalibration ToCalibration(const sim::StereoRigConfig& rig) {
  const sim::PinholeCamera cam = rig.Camera();
  slam::StereoCalibration calib;
  calib.width = cam.width;
  calib.height = cam.height;
  calib.K << cam.fx, 0.0, cam.cx, 0.0, cam.fy, cam.cy, 0.0, 0.0, 1.0;
  calib.baseline_m = rig.baseline_m;
  calib.T_body_cam = rig.T_body_left();
  return calib;
}

slam::StereoFrame ToStereoFrame(int64_t t_ns, const sim::StereoPair& pair) {
  slam::StereoFrame frame;
  frame.t_ns = t_ns;
  frame.left = pair.left.image;
  frame.right = pair.right.image;
  return frame;
}

slam::ImuSample ToImuSample(const sim::ImuMeasurement& m) {
  slam::ImuSample s;
  s.t_ns = m.t_ns;
  s.gyro = m.gyro;
  s.accel = m.accel;
  return s;
}

std::vector<slam::ImuSample> ToImuSamples(const std::vector<sim::ImuMeasurement>& measurements) {
  std::vector<slam::ImuSample> samples;
  samples.reserve(measurements.size());
  for (const auto& m : measurements) samples.push_back(ToImuSample(m));
  return samples;
}

}  // namespace regolith::scenarios
