// KITTI calib.txt projection matrices reproject a known point like the rig's own cameras, and
// poses.txt holds the left camera in the first left camera's frame.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/export/kitti_writer.h"

namespace regolith::sim {
namespace {

using Matrix34 = Eigen::Matrix<double, 3, 4>;

std::map<std::string, Matrix34> ReadCalib(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, Matrix34> out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    Matrix34 M;
    for (int i = 0; i < 12; ++i) s >> M(i / 4, i % 4);
    out[key.substr(0, key.size() - 1)] = M;
  }
  return out;
}

TEST(KittiCalib, ProjectionMatricesReprojectAKnownPoint) {
  const auto dir = (std::filesystem::temp_directory_path() /
                    ("regolith_test_kitti_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  StereoRigConfig rig;
  rig.width = 32;
  rig.height = 24;
  rig.fx = 30.0;
  rig.baseline_m = 0.09;
  KittiWriter writer(dir, rig);
  const auto calib = ReadCalib(dir + "/calib.txt");
  for (const char* key : {"P0", "P1", "P2", "P3", "Tr"}) ASSERT_TRUE(calib.count(key)) << key;

  const Eigen::Vector3d p_left(0.4, -0.3, 5.0);
  const PinholeCamera cam = rig.Camera();
  auto project = [](const Matrix34& P, const Eigen::Vector3d& p) {
    const Eigen::Vector3d h = P * p.homogeneous();
    return Eigen::Vector2d(h.x() / h.z(), h.y() / h.z());
  };
  const Eigen::Vector2d expected_left(cam.fx * 0.4 / 5.0 + cam.cx, cam.fy * -0.3 / 5.0 + cam.cy);
  const Eigen::Vector3d p_right = rig.T_right_left() * p_left;
  const Eigen::Vector2d expected_right(cam.fx * p_right.x() / p_right.z() + cam.cx,
                                       cam.fy * p_right.y() / p_right.z() + cam.cy);
  EXPECT_TRUE(project(calib.at("P0"), p_left).isApprox(expected_left, 1e-10)) << "P0";
  EXPECT_TRUE(project(calib.at("P1"), p_left).isApprox(expected_right, 1e-10)) << "P1";
  EXPECT_NEAR(project(calib.at("P0"), p_left).x() - project(calib.at("P1"), p_left).x(),
              cam.fx * rig.baseline_m / 5.0, 1e-9) << "disparity = f b / z";
  // Tr maps body points into cam0.
  const Eigen::Vector3d p_body(3.0, 0.5, 0.2);
  const Eigen::Vector3d via_tr = calib.at("Tr") * p_body.homogeneous();
  EXPECT_TRUE(via_tr.isApprox(rig.T_body_left().inverse() * p_body, 1e-10));

  cv::Mat image(rig.height, rig.width, CV_8UC1, cv::Scalar(9));
  const Eigen::Isometry3d T0 = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d T1 = T0 * Eigen::Translation3d(0, 0, 0.5);
  writer.AddStereoFrame(0, image, image, T0);
  writer.AddStereoFrame(100000000, image, image, T1);
  writer.AddStereoFrame(1234567891, image, image, T1);  // needs 10 digits in times.txt
  std::ifstream poses(dir + "/poses.txt");
  Matrix34 first, second;
  for (int i = 0; i < 12; ++i) poses >> first(i / 4, i % 4);
  for (int i = 0; i < 12; ++i) poses >> second(i / 4, i % 4);
  EXPECT_TRUE(first.isApprox(Eigen::Isometry3d::Identity().matrix().topRows<3>(), 1e-12));
  EXPECT_NEAR(second(2, 3), 0.5, 1e-9) << "moved 0.5 m along the optical axis";
  EXPECT_TRUE(std::filesystem::exists(dir + "/image_0/000001.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/image_1/000000.png"));
  std::ifstream times(dir + "/times.txt");
  double t0 = -1, t1 = -1, t2 = -1;
  times >> t0 >> t1 >> t2;
  EXPECT_DOUBLE_EQ(t0, 0.0);
  EXPECT_DOUBLE_EQ(t1, 0.1);
  EXPECT_NEAR(t2, 1.234567891, 1e-12) << "the nanosecond stamp survives";
  std::filesystem::remove_all(dir);
}

TEST(KittiCalib, DistortedRigIsRefusedNotWrittenAsIdealCameras) {
  StereoRigConfig rig;
  rig.k1 = -0.1;  // calib.txt has no distortion model: ideal P0/P1 would silently be wrong
  EXPECT_THROW(KittiCalibText(rig), std::invalid_argument);
  rig.k1 = 0.0;
  rig.p2 = 1e-4;
  EXPECT_THROW(KittiCalibText(rig), std::invalid_argument) << "tangential terms count too";
}

}  // namespace
}  // namespace regolith::sim
