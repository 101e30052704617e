#include "slam/common/types.h"

#include <sstream>

namespace regolith::slam {

bool StereoCalibration::IsValid(std::string* why) const {
  std::ostringstream msg;
  const double rot_err =
      (T_body_cam.linear().transpose() * T_body_cam.linear() - Eigen::Matrix3d::Identity()).norm();
  if (width <= 0 || height <= 0) {
    msg << "calibration: image size must be positive, got " << width << "x" << height;
  } else if (!(fx() > 0.0) || !(fy() > 0.0)) {
    msg << "calibration: focal lengths must be positive, got fx=" << fx() << " fy=" << fy();
  } else if (!(cx() > 0.0 && cx() < width && cy() > 0.0 && cy() < height)) {
    msg << "calibration: principal point (" << cx() << ", " << cy() << ") outside the "
        << width << "x" << height << " image";
  } else if (!(baseline_m > 0.0)) {
    msg << "calibration: baseline_m must be positive, got " << baseline_m;
  } else if (!T_body_cam.matrix().allFinite() || rot_err > 1e-6) {
    msg << "calibration: T_body_cam rotation is not orthonormal (|RᵀR − I| = " << rot_err << ")";
  } else {
    return true;
  }
  if (why) *why = msg.str();
  return false;
}

}  // namespace regolith::slam
