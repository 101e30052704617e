#include "slam/io/euroc_reader.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "slam/io/csv.h"

namespace regolith::slam::io {
namespace fs = std::filesystem;

struct EurocDataset::Rectification {
  cv::Mat map_x[2], map_y[2];  ///< per camera (0 = left), CV_32FC1
};

namespace {

bool AlreadyRectified(const EurocCamera& c0, const EurocCamera& c1, const Eigen::Isometry3d& T_c0_c1) {
  auto zero = [](const std::vector<double>& d) {
    for (double v : d) if (v != 0.0) return false;
    return true;
  };
  const double b = T_c0_c1.translation().x();
  return zero(c0.distortion) && zero(c1.distortion) &&
         (c0.intrinsics - c1.intrinsics).norm() <= 1e-9 * c0.intrinsics.norm() &&
         (T_c0_c1.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-9 && b > 0.0 &&
         T_c0_c1.translation().tail<2>().norm() < 1e-9 * b;
}

cv::Mat CameraMatrix(const EurocCamera& c) {
  return (cv::Mat_<double>(3, 3) << c.intrinsics[0], 0, c.intrinsics[2], 0, c.intrinsics[1],
          c.intrinsics[3], 0, 0, 1);
}

std::vector<std::pair<int64_t, std::string>> ReadImageList(const std::string& cam_dir) {
  const std::string path = cam_dir + "/data.csv";
  std::vector<std::pair<int64_t, std::string>> list;
  for (const CsvRow& row : ReadCsv(path)) {
    CsvRequireFields(path, row, 2);
    list.emplace_back(CsvInt64(path, row, 0), cam_dir + "/data/" + row.fields[1]);
    if (list.size() > 1 && list.back().first <= list[list.size() - 2].first) {
      throw std::runtime_error(path + ":" + std::to_string(row.line) + ": timestamps must increase");
    }
  }
  if (list.empty()) throw std::runtime_error(path + ": no images listed");
  return list;
}

std::vector<ImuSample> ReadImu(const std::string& path) {
  std::vector<ImuSample> imu;
  for (const CsvRow& row : ReadCsv(path)) {
    CsvRequireFields(path, row, 7);
    ImuSample s;
    s.t_ns = CsvInt64(path, row, 0);
    for (int i = 0; i < 3; ++i) s.gyro[i] = CsvDouble(path, row, 1 + i);
    for (int i = 0; i < 3; ++i) s.accel[i] = CsvDouble(path, row, 4 + i);
    if (!imu.empty() && s.t_ns <= imu.back().t_ns) {
      throw std::runtime_error(path + ":" + std::to_string(row.line) + ": timestamps must increase");
    }
    imu.push_back(s);
  }
  return imu;
}

std::vector<GroundTruthPose> ReadGroundTruth(const std::string& path) {
  std::vector<GroundTruthPose> poses;
  for (const CsvRow& row : ReadCsv(path)) {
    CsvRequireFields(path, row, 8);
    GroundTruthPose g;
    g.t_ns = CsvInt64(path, row, 0);
    g.T_world_body.translation() << CsvDouble(path, row, 1), CsvDouble(path, row, 2), CsvDouble(path, row, 3);
    const Eigen::Quaterniond q(CsvDouble(path, row, 4), CsvDouble(path, row, 5), CsvDouble(path, row, 6),
                               CsvDouble(path, row, 7));
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      throw std::runtime_error(path + ":" + std::to_string(row.line) + ": quaternion is not unit length");
    }
    g.T_world_body.linear() = q.normalized().toRotationMatrix();
    if (row.fields.size() >= 17) {
      for (int i = 0; i < 3; ++i) {
        g.v_world[i] = CsvDouble(path, row, 8 + i);
        g.gyro_bias[i] = CsvDouble(path, row, 11 + i);
        g.accel_bias[i] = CsvDouble(path, row, 14 + i);
      }
    }
    poses.push_back(g);
  }
  return poses;
}

std::string FindMav0(const std::string& dir) {
  if (fs::is_directory(fs::path(dir) / "mav0")) return (fs::path(dir) / "mav0").string();
  if (fs::is_directory(fs::path(dir) / "cam0")) return dir;
  throw std::runtime_error(dir + ": not a EuRoC dataset (no mav0/ or cam0/ folder)");
}

}  // namespace

EurocDataset::EurocDataset() = default;
EurocDataset::~EurocDataset() = default;
EurocDataset::EurocDataset(EurocDataset&&) noexcept = default;
EurocDataset& EurocDataset::operator=(EurocDataset&&) noexcept = default;

/// The rectified stereo calibration of a EuRoC pair; fills *rectify when the pair needs remapping.
StereoCalibration EurocDataset::StereoCalibrationOf(const EurocCamera& c0, const EurocCamera& c1,
                                                    const Eigen::Isometry3d& T_body_imu,
                                                    std::unique_ptr<Rectification>* rectify) {
  // Body = IMU frame, as in EuRoC (its imu0 T_BS is the identity, but do not rely on it).
  const Eigen::Isometry3d T_imu_cam0 = T_body_imu.inverse() * c0.T_body_cam;
  const Eigen::Isometry3d T_c0_c1 = c0.T_body_cam.inverse() * c1.T_body_cam;
  StereoCalibration cal;
  cal.width = c0.width;
  cal.height = c0.height;
  if (AlreadyRectified(c0, c1, T_c0_c1)) {
    cal.K << c0.intrinsics[0], 0, c0.intrinsics[2], 0, c0.intrinsics[1], c0.intrinsics[3], 0, 0, 1;
    cal.baseline_m = T_c0_c1.translation().x();
    cal.T_body_cam = T_imu_cam0;
  } else {
    const Eigen::Isometry3d T_c1_c0 = T_c0_c1.inverse();
    cv::Mat R(3, 3, CV_64F), T(3, 1, CV_64F), R1, R2, P1, P2, Q;
    for (int r = 0; r < 3; ++r) {
      T.at<double>(r) = T_c1_c0.translation()[r];
      for (int c = 0; c < 3; ++c) R.at<double>(r, c) = T_c1_c0.linear()(r, c);
    }
    const cv::Size size(c0.width, c0.height);
    cv::stereoRectify(CameraMatrix(c0), c0.distortion, CameraMatrix(c1), c1.distortion, size, R, T,
                      R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
    (*rectify) = std::make_unique<Rectification>();
    cv::initUndistortRectifyMap(CameraMatrix(c0), c0.distortion, R1, P1, size, CV_32FC1,
                                (*rectify)->map_x[0], (*rectify)->map_y[0]);
    cv::initUndistortRectifyMap(CameraMatrix(c1), c1.distortion, R2, P2, size, CV_32FC1,
                                (*rectify)->map_x[1], (*rectify)->map_y[1]);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) cal.K(r, c) = P1.at<double>(r, c);
    }
    cal.baseline_m = -P2.at<double>(0, 3) / P2.at<double>(0, 0);
    Eigen::Matrix3d R1e;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R1e(r, c) = R1.at<double>(r, c);
    }
    Eigen::Isometry3d T_cam0_rect = Eigen::Isometry3d::Identity();
    T_cam0_rect.linear() = R1e.transpose();  // p_rect = R1 p_cam0
    cal.T_body_cam = T_imu_cam0 * T_cam0_rect;
  }
  return cal;
}

EurocDataset EurocDataset::Open(const std::string& dir) {
  EurocDataset d;
  d.mav0_ = FindMav0(dir);
  const EurocCamera c0 = ReadEurocCameraYaml(d.mav0_ + "/cam0/sensor.yaml");
  const EurocCamera c1 = ReadEurocCameraYaml(d.mav0_ + "/cam1/sensor.yaml");
  d.imu_noise_ = ReadEurocImuYaml(d.mav0_ + "/imu0/sensor.yaml");
  if (c0.width != c1.width || c0.height != c1.height) {
    throw std::runtime_error(d.mav0_ + "/cam1/sensor.yaml: resolution differs from cam0's");
  }
  d.camera_rate_hz_ = c0.rate_hz;
  d.calibration_ = StereoCalibrationOf(c0, c1, d.imu_noise_.T_body_imu, &d.rectify_);
  const StereoCalibration& cal = d.calibration_;
  std::string why;
  if (!cal.IsValid(&why)) throw std::runtime_error(d.mav0_ + ": invalid stereo calibration: " + why);

  const auto left = ReadImageList(d.mav0_ + "/cam0");
  const auto right_list = ReadImageList(d.mav0_ + "/cam1");
  const std::map<int64_t, std::string> right(right_list.begin(), right_list.end());
  for (const auto& [t_ns, file] : left) {
    const auto it = right.find(t_ns);
    if (it == right.end()) {
      ++d.unpaired_frames_;
      continue;
    }
    d.frames_.push_back({t_ns, file, it->second});
  }
  if (d.frames_.empty()) throw std::runtime_error(d.mav0_ + ": no cam0/cam1 image pairs with equal timestamps");
  d.imu_ = ReadImu(d.mav0_ + "/imu0/data.csv");
  const std::string gt = d.mav0_ + "/state_groundtruth_estimate0/data.csv";
  if (fs::exists(gt)) d.ground_truth_ = ReadGroundTruth(gt);
  return d;
}

StereoFrame EurocDataset::LoadFrame(size_t i) const {
  const FrameFiles& f = frames_.at(i);
  StereoFrame frame;
  frame.t_ns = f.t_ns;
  cv::Mat* out[2] = {&frame.left, &frame.right};
  const std::string* files[2] = {&f.left, &f.right};
  for (int cam = 0; cam < 2; ++cam) {
    cv::Mat image = cv::imread(*files[cam], cv::IMREAD_UNCHANGED);
    if (image.empty()) throw std::runtime_error(*files[cam] + ": cannot read image");
    if (image.depth() != CV_8U) throw std::runtime_error(*files[cam] + ": expected an 8-bit image");
    if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
    if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2GRAY);
    if (image.cols != calibration_.width || image.rows != calibration_.height) {
      throw std::runtime_error(*files[cam] + ": size " + std::to_string(image.cols) + "x" +
                               std::to_string(image.rows) + " differs from sensor.yaml");
    }
    if (rectify_) {
      cv::remap(image, *out[cam], rectify_->map_x[cam], rectify_->map_y[cam], cv::INTER_LINEAR);
    } else {
      *out[cam] = image;
    }
  }
  return frame;
}

}  // namespace regolith::slam::io
