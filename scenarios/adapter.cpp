#include "scenarios/adapter.h"

namespace regolith::scenarios {

slam::io::EurocCamera ToRawCamera(const sim::StereoRigConfig& rig, int cam) {
  const sim::PinholeCamera k = rig.Camera();
  slam::io::EurocCamera c;
  c.width = k.width;
  c.height = k.height;
  c.intrinsics << k.fx, k.fy, k.cx, k.cy;
  c.distortion = {k.k1, k.k2, k.p1, k.p2};
  c.T_body_cam = cam == 0 ? rig.T_body_left() : rig.T_body_left() * rig.T_right_left().inverse();
  return c;
}

slam::io::StereoRectifier ToRectifier(const sim::StereoRigConfig& rig) {
  return slam::io::StereoRectifier(ToRawCamera(rig, 0), ToRawCamera(rig, 1), Eigen::Isometry3d::Identity());
}

slam::StereoCalibration ToCalibration(const sim::StereoRigConfig& rig) { return ToRectifier(rig).calibration(); }

slam::StereoFrame ToStereoFrame(int64_t t_ns, const sim::StereoPair& pair, const slam::io::StereoRectifier& rectifier) {
  slam::StereoFrame frame;
  frame.t_ns = t_ns;
  frame.left = rectifier.Rectify(0, pair.left.image);
  frame.right = rectifier.Rectify(1, pair.right.image);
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
