#pragma once
// Reader of EuRoC/ASL datasets (mav0/cam0, cam1, imu0, state_groundtruth_estimate0), as recorded
// by real rovers or written by regolith's simulator. Stereo frames are loaded on demand.
// Unrectified pairs (distortion, rotated cameras, as in the original EuRoC) are rectified with
// OpenCV when loaded; an already rectified pair (regolith's own output) is returned unchanged.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "slam/common/types.h"

namespace regolith::slam::io {

class StereoRectifier;

/// One EuRoC camera's sensor.yaml.
struct EurocCamera {
  int width = 0, height = 0;                                      ///< [px]
  double rate_hz = 0.0;                                           ///< [Hz]
  Eigen::Vector4d intrinsics = Eigen::Vector4d::Zero();           ///< fu, fv, cu, cv [px]
  std::vector<double> distortion;                                 ///< radial-tangential k1 k2 p1 p2 [-]
  Eigen::Isometry3d T_body_cam = Eigen::Isometry3d::Identity();   ///< T_BS
};

/// imu0/sensor.yaml noise model (Kalibr convention).
struct EurocImuNoise {
  double rate_hz = 0.0;               ///< [Hz]
  double gyro_noise_density = 0.0;    ///< [rad/s/√Hz]
  double gyro_random_walk = 0.0;      ///< [rad/s²/√Hz]
  double accel_noise_density = 0.0;   ///< [m/s²/√Hz]
  double accel_random_walk = 0.0;     ///< [m/s³/√Hz]
  Eigen::Isometry3d T_body_imu = Eigen::Isometry3d::Identity();
};

/// Ground truth of the SLAM's body, the IMU: the file's body poses moved by imu0's T_BS
/// (body_frame.h) when that is not the identity.
struct GroundTruthPose {
  int64_t t_ns = 0;
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();  ///< body = IMU
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();     ///< [m/s] (0 if the file has no velocity)
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();   ///< [rad/s]
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  ///< [m/s²]
};

EurocCamera ReadEurocCameraYaml(const std::string& path);
EurocImuNoise ReadEurocImuYaml(const std::string& path);

class EurocDataset {
 public:
  /// `dir` is the sequence folder (containing mav0/) or mav0 itself. Reads calibration, the
  /// frame lists, IMU and (if present) ground truth, and checks them: increasing stamps,
  /// well-formed rows whose images exist, equal cam0/cam1 stamps. Throws std::runtime_error
  /// naming the file and line of anything missing, malformed or inconsistent.
  static EurocDataset Open(const std::string& dir);

  const StereoCalibration& calibration() const { return calibration_; }
  bool rectifies() const;  ///< images are remapped on load (lens distortion or rotated cameras)
  const EurocImuNoise& imu_noise() const { return imu_noise_; }
  double camera_rate_hz() const { return camera_rate_hz_; }
  size_t size() const { return frames_.size(); }
  int64_t frame_time_ns(size_t i) const { return frames_.at(i).t_ns; }
  /// Left/right images of frame i (CV_8UC1, rectified); throws naming the file if unreadable.
  StereoFrame LoadFrame(size_t i) const;
  const std::vector<ImuSample>& imu() const { return imu_; }
  bool has_ground_truth() const { return !ground_truth_.empty(); }
  const std::vector<GroundTruthPose>& ground_truth() const { return ground_truth_; }
  /// Empty if imu0 covers the image span, else the gap (file and times). Odometry that needs
  /// the IMU must refuse such a dataset; SimulatedOdometry may run with a warning.
  const std::string& imu_coverage_issue() const { return imu_coverage_issue_; }

  ~EurocDataset();
  EurocDataset(EurocDataset&&) noexcept;
  EurocDataset& operator=(EurocDataset&&) noexcept;

 private:
  EurocDataset();
  struct FrameFiles {
    int64_t t_ns = 0;
    std::string left, right;
  };
  std::string mav0_;
  StereoCalibration calibration_;
  EurocImuNoise imu_noise_;
  double camera_rate_hz_ = 0.0;
  std::vector<FrameFiles> frames_;
  std::vector<ImuSample> imu_;
  std::vector<GroundTruthPose> ground_truth_;
  std::string imu_coverage_issue_;
  std::unique_ptr<StereoRectifier> rectifier_;  ///< the one rectification code (stereo_rectification.h)
};

}  // namespace regolith::slam::io
