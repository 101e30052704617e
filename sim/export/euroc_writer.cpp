#include "sim/export/euroc_writer.h"

#include <tbb/parallel_for.h>

#include <opencv2/imgcodecs.hpp>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace regolith::sim {
namespace fs = std::filesystem;
namespace {

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

void MakeDirs(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create directory (" + ec.message() + ")");
}

/// EuRoC's T_BS block: a 4x4 row-major matrix as {cols, rows, data}.
std::string TbsBlock(const Eigen::Isometry3d& T_body_sensor) {
  std::ostringstream s;
  s << "T_BS:\n  cols: 4\n  rows: 4\n  data: [";
  const Eigen::Matrix4d M = T_body_sensor.matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      s << FormatExact(M(r, c)) << (r == 3 && c == 3 ? "]\n" : c == 3 ? "," : ", ");
    }
    if (r < 3) s << "\n         ";
  }
  return s.str();
}

/// IMU states moved to the declared body B (the IMU at T_B_imu): T_world_B = T_world_imu·T_imu_B,
/// and B's origin moves with v_B = v_imu + R_world_imu·(ω_imu × p_imu_B).
std::vector<GroundTruthState> InDeclaredBody(std::vector<GroundTruthState> states, const Eigen::Isometry3d& T_body_imu) {
  const Eigen::Isometry3d T_imu_body = T_body_imu.inverse();
  for (GroundTruthState& s : states) {
    const Eigen::Matrix3d R_world_imu = s.T_world_body.linear();
    s.v_world += R_world_imu * s.omega_body.cross(T_imu_body.translation());
    s.T_world_body = s.T_world_body * T_imu_body;
  }
  return states;
}

void WritePng(const std::string& path, const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC1) {
    throw std::invalid_argument(path + ": expected a non-empty CV_8UC1 image");
  }
  if (!cv::imwrite(path, image, {cv::IMWRITE_PNG_COMPRESSION, 1})) {
    throw std::runtime_error(path + ": cannot write PNG");
  }
}

}  // namespace

std::string CameraSensorYaml(const StereoRigConfig& rig, int cam, double rate_hz, const Eigen::Isometry3d& T_body_imu) {
  const PinholeCamera k = rig.Camera();
  // The rig's "body" is the simulation's, the IMU.
  const Eigen::Isometry3d T_imu_cam =
      cam == 0 ? rig.T_body_left() : rig.T_body_left() * rig.T_right_left().inverse();
  const Eigen::Isometry3d T_body_cam = T_body_imu * T_imu_cam;
  std::ostringstream s;
  s << "# General sensor definitions.\n"
    << "sensor_type: camera\n"
    << "comment: regolith simulated stereo head, " << (cam == 0 ? "left" : "right")
    << " camera" << (k.HasDistortion() ? " (lens distortion; rectified once undistorted)" : " (rectified)")
    << "\n\n"
    << "# Sensor extrinsics wrt. the body-frame.\n"
    << TbsBlock(T_body_cam) << "\n"
    << "# Camera specific definitions.\n"
    << "rate_hz: " << FormatExact(rate_hz) << "\n"
    << "resolution: [" << k.width << ", " << k.height << "]\n"
    << "camera_model: pinhole\n"
    << "intrinsics: [" << FormatExact(k.fx) << ", " << FormatExact(k.fy) << ", "
    << FormatExact(k.cx) << ", " << FormatExact(k.cy) << "] #fu, fv, cu, cv\n"
    << "distortion_model: radial-tangential\n"
    << "distortion_coefficients: [" << FormatExact(k.k1) << ", " << FormatExact(k.k2) << ", "
    << FormatExact(k.p1) << ", " << FormatExact(k.p2) << "]\n";
  return s.str();
}

std::string ImuSensorYaml(const ImuConfig& imu) {
  std::ostringstream s;
  s << "#Default imu sensor yaml file\n"
    << "sensor_type: imu\n"
    << "comment: regolith simulated IMU (ADIS16448-class noise model)\n\n"
    << "# Sensor extrinsics wrt. the body-frame.\n"
    << TbsBlock(imu.dataset_body.T_body_imu())
    << "rate_hz: " << FormatExact(imu.rate_hz) << "\n\n"
    << "# inertial sensor noise model parameters (static)\n"
    << "gyroscope_noise_density: " << FormatExact(imu.gyro_noise_density)
    << "     # [ rad / s / sqrt(Hz) ]   ( gyro \"white noise\" )\n"
    << "gyroscope_random_walk: " << FormatExact(imu.gyro_random_walk)
    << "       # [ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )\n"
    << "accelerometer_noise_density: " << FormatExact(imu.accel_noise_density)
    << "  # [ m / s^2 / sqrt(Hz) ]   ( accel \"white noise\" )\n"
    << "accelerometer_random_walk: " << FormatExact(imu.accel_random_walk)
    << "    # [ m / s^3 / sqrt(Hz) ].  ( accel bias diffusion )\n";
  return s.str();
}

EurocWriter::EurocWriter(const std::string& dir, const StereoRigConfig& rig, double camera_rate_hz,
                         const ImuConfig& imu)
    : mav0_((fs::path(dir) / "mav0").string()), T_body_imu_(imu.dataset_body.T_body_imu()) {
  for (int cam = 0; cam < 2; ++cam) {
    const std::string cam_dir = mav0_ + "/cam" + std::to_string(cam);
    MakeDirs(cam_dir + "/data");
    WriteText(cam_dir + "/sensor.yaml", CameraSensorYaml(rig, cam, camera_rate_hz, T_body_imu_));
    cam_csv_[cam].open(cam_dir + "/data.csv");
    if (!cam_csv_[cam]) throw std::runtime_error(cam_dir + "/data.csv: cannot open for writing");
    cam_csv_[cam] << "#timestamp [ns],filename\n";
  }
  MakeDirs(mav0_ + "/imu0");
  WriteText(mav0_ + "/imu0/sensor.yaml", ImuSensorYaml(imu));
  MakeDirs(mav0_ + "/state_groundtruth_estimate0");
  WriteText(mav0_ + "/state_groundtruth_estimate0/sensor.yaml",
            "# Sensor extrinsics wrt. the body-frame.\nsensor_type: visual-inertial\n"
            "comment: regolith exact ground truth of the body frame (see body.yaml), from the "
            "trajectory spline; biases are the simulated true biases of imu0.\n\n" +
                TbsBlock(Eigen::Isometry3d::Identity()));
  WriteText(mav0_ + "/body.yaml",
            T_body_imu_.matrix() == Eigen::Matrix4d::Identity()
                ? "# Body frame definition\ncomment: The body frame is the IMU frame (imu0).\n"
                : "# Body frame definition\ncomment: A declared body frame; imu0/sensor.yaml's T_BS gives "
                  "the IMU in it. Ground truth is of this body.\n");
}

std::array<std::string, 2> EurocWriter::AddStereoFrame(int64_t t_ns, const cv::Mat& left,
                                                       const cv::Mat& right) {
  const std::string name = std::to_string(t_ns) + ".png";
  const cv::Mat* images[2] = {&left, &right};
  std::array<std::string, 2> paths;
  for (int cam = 0; cam < 2; ++cam) paths[cam] = mav0_ + "/cam" + std::to_string(cam) + "/data/" + name;
  // PNG encoding dominates writing: both cameras at once (the CSV rows stay in order below).
  tbb::parallel_for(0, 2, [&](int cam) { WritePng(paths[cam], *images[cam]); });
  for (int cam = 0; cam < 2; ++cam) {
    cam_csv_[cam] << t_ns << ',' << name << '\n';
    cam_csv_[cam].flush();
    if (!cam_csv_[cam]) throw std::runtime_error(mav0_ + "/cam" + std::to_string(cam) + "/data.csv: write failed");
  }
  frame_t_ns_.push_back(t_ns);
  return paths;
}

void EurocWriter::WriteImu(const std::vector<ImuMeasurement>& samples) const {
  const std::string path = mav0_ + "/imu0/data.csv";
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
         "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n";
  for (const auto& m : samples) {
    out << m.t_ns;
    for (int i = 0; i < 3; ++i) out << ',' << FormatExact(m.gyro[i]);
    for (int i = 0; i < 3; ++i) out << ',' << FormatExact(m.accel[i]);
    out << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

void EurocWriter::WriteGroundTruth(const std::vector<GroundTruthState>& states) const {
  WriteEurocGroundTruthCsv(mav0_ + "/state_groundtruth_estimate0/data.csv", InDeclaredBody(states, T_body_imu_));
}

void EurocWriter::WriteTimestamps(const std::string& path) const {
  std::ostringstream s;
  for (int64_t t : frame_t_ns_) s << t << '\n';
  WriteText(path, s.str());
}

}  // namespace regolith::sim
