#pragma once
// Stereo rectification of a raw camera pair (lens distortion, rotated cameras, as in the
// original EuRoC): the rectified calibration the SLAM core works in, and the remap of raw images
// into it. The EuRoC reader and the scenarios adapter both rectify through this one class, so
// the in-memory and the on-disk path agree. An already rectified pair is passed through.
#include <memory>

#include "slam/common/types.h"
#include "slam/io/euroc_reader.h"

namespace regolith::slam::io {

class StereoRectifier {
 public:
  /// Rectifies cam0/cam1 (T_BS of each) with the body = IMU frame `T_body_imu`. Throws
  /// std::runtime_error with the reason when the pair cannot be rectified.
  StereoRectifier(const EurocCamera& cam0, const EurocCamera& cam1, const Eigen::Isometry3d& T_body_imu);
  ~StereoRectifier();
  StereoRectifier(StereoRectifier&&) noexcept;
  StereoRectifier& operator=(StereoRectifier&&) noexcept;

  /// Rectified left camera: K (P1), baseline (from P2) and T_body_cam of the rectified frame.
  const StereoCalibration& calibration() const { return calibration_; }
  bool remaps() const { return maps_ != nullptr; }  ///< false: the pair is already rectified
  /// Raw image of camera `cam` (0 = left) -> rectified image (bilinear); unchanged if !remaps().
  cv::Mat Rectify(int cam, const cv::Mat& raw) const;

 private:
  struct Maps;
  StereoCalibration calibration_;
  std::unique_ptr<Maps> maps_;
};

}  // namespace regolith::slam::io
