#pragma once
// EuRoC/ASL dataset writer (the layout of the ETH EuRoC MAV sequences), so that EuRoC readers
// (ORB-SLAM3 examples, RTAB-Map, OpenVINS, Kalibr) accept the tree as it is:
//   DIR/mav0/body.yaml
//   DIR/mav0/cam{0,1}/data/<t_ns>.png, data.csv, sensor.yaml
//   DIR/mav0/imu0/data.csv, sensor.yaml
//   DIR/mav0/state_groundtruth_estimate0/data.csv, sensor.yaml
// Body = IMU frame (imu0's T_BS is the identity), as in EuRoC, unless the IMU config declares
// another body frame (ImuConfig::dataset_body): then imu0's and the cameras' T_BS and the ground
// truth are those of that body, as a real rig's would be.
#include <opencv2/core.hpp>
#include <array>
#include <fstream>
#include <string>
#include <vector>

#include "sim/export/ground_truth.h"
#include "sim/motion/imu.h"
#include "sim/render/camera.h"

namespace regolith::sim {

class EurocWriter {
 public:
  /// Creates the tree under `dir` and writes every sensor.yaml; throws naming the path on failure.
  /// The body frame is `imu.dataset_body` (the IMU itself by default).
  EurocWriter(const std::string& dir, const StereoRigConfig& rig, double camera_rate_hz,
              const ImuConfig& imu);
  /// Writes cam0/cam1 PNGs (CV_8UC1) named by the timestamp and appends to both data.csv files.
  /// Returns the two PNG paths written.
  std::array<std::string, 2> AddStereoFrame(int64_t t_ns, const cv::Mat& left, const cv::Mat& right);
  void WriteImu(const std::vector<ImuMeasurement>& samples) const;
  /// `states` are of the IMU (the simulation's body); they are written for the declared body.
  void WriteGroundTruth(const std::vector<GroundTruthState>& states) const;
  /// ORB-SLAM3-style times file: one cam0 timestamp [ns] per line.
  void WriteTimestamps(const std::string& path) const;
  const std::string& mav0() const { return mav0_; }

 private:
  std::string mav0_;
  Eigen::Isometry3d T_body_imu_;  ///< the declared body frame (identity: body = IMU)
  std::ofstream cam_csv_[2];
  std::vector<int64_t> frame_t_ns_;
};

/// The sensor.yaml text of one camera of the rig (cam 0 = left, 1 = right); its T_BS is
/// T_body_imu·T_imu_cam.
std::string CameraSensorYaml(const StereoRigConfig& rig, int cam, double rate_hz,
                             const Eigen::Isometry3d& T_body_imu = Eigen::Isometry3d::Identity());
/// The imu0 sensor.yaml text (Kalibr/EuRoC noise model fields; T_BS = imu.dataset_body).
std::string ImuSensorYaml(const ImuConfig& imu);

}  // namespace regolith::sim
