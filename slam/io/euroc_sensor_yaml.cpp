// EuRoC sensor.yaml parsing (camera and IMU). Accepts the OpenCV "%YAML:1.0" header some
// copies of EuRoC carry.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "slam/io/euroc_reader.h"

namespace regolith::slam::io {
namespace {

YAML::Node LoadSensorYaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open sensor file");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (s.rfind("%YAML:", 0) == 0) s = "#" + s;  // OpenCV-style header: not a YAML 1.2 directive
  try {
    YAML::Node root = YAML::Load(s);
    if (!root.IsMap()) throw std::runtime_error(path + ": expected a map of keys");
    return root;
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

[[noreturn]] void Fail(const std::string& path, const YAML::Node& node, const std::string& key,
                       const std::string& what) {
  const int line = node.IsDefined() && !node.Mark().is_null() ? node.Mark().line + 1 : 1;
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + key + ": " + what);
}

YAML::Node Require(const std::string& path, const YAML::Node& root, const std::string& key) {
  const YAML::Node n = root[key];
  if (!n.IsDefined()) throw std::runtime_error(path + ": missing key '" + key + "'");
  return n;
}

double Number(const std::string& path, const YAML::Node& n, const std::string& key) {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) Fail(path, n, key, "not a number");
  return v;
}

std::vector<double> Numbers(const std::string& path, const YAML::Node& root, const std::string& key,
                            size_t min_count, size_t max_count) {
  const YAML::Node n = Require(path, root, key);
  if (!n.IsSequence() || n.size() < min_count || n.size() > max_count) {
    Fail(path, n, key, "expected a list of " + std::to_string(min_count) +
                           (min_count == max_count ? "" : ".." + std::to_string(max_count)) + " numbers");
  }
  std::vector<double> v;
  for (size_t i = 0; i < n.size(); ++i) v.push_back(Number(path, n[i], key));
  return v;
}

std::string Text(const std::string& path, const YAML::Node& root, const std::string& key) {
  const YAML::Node n = Require(path, root, key);
  if (!n.IsScalar()) Fail(path, n, key, "expected a string");
  return n.Scalar();
}

Eigen::Isometry3d ReadTbs(const std::string& path, const YAML::Node& root) {
  const YAML::Node tbs = Require(path, root, "T_BS");
  if (!tbs.IsMap()) Fail(path, tbs, "T_BS", "expected {cols, rows, data}");
  const std::vector<double> data = Numbers(path, tbs, "data", 16, 16);
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = data[i];
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = M.topLeftCorner<3, 3>();
  T.translation() = M.topRightCorner<3, 1>();
  const double orthogonality = (T.linear() * T.linear().transpose() - Eigen::Matrix3d::Identity()).norm();
  if (orthogonality > 1e-6) Fail(path, tbs, "T_BS", "rotation part is not orthonormal");
  return T;
}

}  // namespace

EurocCamera ReadEurocCameraYaml(const std::string& path) {
  const YAML::Node root = LoadSensorYaml(path);
  EurocCamera cam;
  cam.T_body_cam = ReadTbs(path, root);
  cam.rate_hz = Number(path, Require(path, root, "rate_hz"), "rate_hz");
  const std::vector<double> res = Numbers(path, root, "resolution", 2, 2);
  cam.width = static_cast<int>(res[0]);
  cam.height = static_cast<int>(res[1]);
  if (cam.width <= 0 || cam.height <= 0) Fail(path, root["resolution"], "resolution", "must be positive");
  const std::string model = Text(path, root, "camera_model");
  if (model != "pinhole") Fail(path, root["camera_model"], "camera_model", "'" + model + "' is not supported (pinhole only)");
  const std::vector<double> k = Numbers(path, root, "intrinsics", 4, 4);
  cam.intrinsics = Eigen::Vector4d(k[0], k[1], k[2], k[3]);
  const std::string dist = Text(path, root, "distortion_model");
  if (dist != "radial-tangential" && dist != "radtan") {
    Fail(path, root["distortion_model"], "distortion_model", "'" + dist + "' is not supported (radial-tangential only)");
  }
  cam.distortion = Numbers(path, root, "distortion_coefficients", 4, 5);
  return cam;
}

EurocImuNoise ReadEurocImuYaml(const std::string& path) {
  const YAML::Node root = LoadSensorYaml(path);
  EurocImuNoise imu;
  imu.T_body_imu = ReadTbs(path, root);
  imu.rate_hz = Number(path, Require(path, root, "rate_hz"), "rate_hz");
  imu.gyro_noise_density = Number(path, Require(path, root, "gyroscope_noise_density"), "gyroscope_noise_density");
  imu.gyro_random_walk = Number(path, Require(path, root, "gyroscope_random_walk"), "gyroscope_random_walk");
  imu.accel_noise_density =
      Number(path, Require(path, root, "accelerometer_noise_density"), "accelerometer_noise_density");
  imu.accel_random_walk =
      Number(path, Require(path, root, "accelerometer_random_walk"), "accelerometer_random_walk");
  return imu;
}

}  // namespace regolith::slam::io
