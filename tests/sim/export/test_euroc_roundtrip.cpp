// EuRoC write (sim/export) -> read (slam/io) is lossless; the sensor files carry every EuRoC
// field and are readable by OpenCV's FileStorage (as RTAB-Map/ORB-SLAM-style readers use).
#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/core.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>
#include <cmath>
#include <random>

#include "sim/export/depth_exr.h"
#include "sim/export/euroc_writer.h"
#include "sim/export/orbslam_settings.h"
#include "slam/io/euroc_reader.h"
#include "tests/sim/motion/motion_test_util.h"

namespace regolith::sim {
namespace {

std::string TempDir(const std::string& name) {
  // The pid keeps parallel runs of the suite (ctest -j, two build trees) out of each other's way.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("regolith_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

StereoRigConfig SmallRig() {
  StereoRigConfig rig;
  rig.width = 64;
  rig.height = 48;
  rig.fx = 55.5;
  rig.baseline_m = 0.12;
  return rig;
}

TEST(EurocRoundTrip, WriteThenReadIsLossless) {
  const std::string dir = TempDir("euroc");
  const StereoRigConfig rig = SmallRig();
  ImuConfig imu_config;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  cv::RNG cv_rng(11);
  std::vector<cv::Mat> lefts, rights;
  std::vector<ImuMeasurement> imu;
  std::vector<GroundTruthState> truth;
  {
    EurocWriter writer(dir, rig, 10.0, imu_config);
    for (int k = 0; k < 4; ++k) {
      cv::Mat left(rig.height, rig.width, CV_8UC1), right(rig.height, rig.width, CV_8UC1);
      cv_rng.fill(left, cv::RNG::UNIFORM, 0, 256);
      cv_rng.fill(right, cv::RNG::UNIFORM, 0, 256);
      writer.AddStereoFrame(k * 100000000LL + 1403636579763555584LL, left, right);
      lefts.push_back(left);
      rights.push_back(right);
    }
    for (int k = 0; k < 50; ++k) {
      ImuMeasurement m;
      m.t_ns = 1403636579763555584LL + k * 5000000LL;
      m.gyro = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * 0.1;
      m.accel = Eigen::Vector3d(normal(rng), normal(rng), 9.81 + normal(rng));
      m.gyro_bias = Eigen::Vector3d::Constant(1e-4 * k);
      m.accel_bias = Eigen::Vector3d::Constant(-2e-3 * k);
      imu.push_back(m);
      GroundTruthState s;
      s.t_ns = m.t_ns;
      s.T_world_body = Eigen::Translation3d(normal(rng), normal(rng), normal(rng)) *
                       Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d(1, 2, 3).normalized());
      s.v_world = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
      s.gyro_bias = m.gyro_bias;
      s.accel_bias = m.accel_bias;
      truth.push_back(s);
    }
    writer.WriteImu(imu);
    writer.WriteGroundTruth(truth);
  }
  const slam::io::EurocDataset data = slam::io::EurocDataset::Open(dir);
  EXPECT_FALSE(data.rectifies()) << "regolith's own output is already rectified";
  ASSERT_EQ(data.size(), 4u);
  for (size_t k = 0; k < data.size(); ++k) {
    const slam::StereoFrame f = data.LoadFrame(k);
    EXPECT_EQ(f.t_ns, static_cast<int64_t>(k) * 100000000LL + 1403636579763555584LL);
    EXPECT_EQ(cv::norm(f.left, lefts[k], cv::NORM_INF), 0.0) << "left image " << k << " byte-equal";
    EXPECT_EQ(cv::norm(f.right, rights[k], cv::NORM_INF), 0.0) << "right image " << k << " byte-equal";
  }
  ASSERT_EQ(data.imu().size(), imu.size());
  for (size_t k = 0; k < imu.size(); ++k) {
    EXPECT_EQ(data.imu()[k].t_ns, imu[k].t_ns);
    EXPECT_EQ(data.imu()[k].gyro, imu[k].gyro) << "exact doubles, sample " << k;
    EXPECT_EQ(data.imu()[k].accel, imu[k].accel) << "exact doubles, sample " << k;
  }
  ASSERT_EQ(data.ground_truth().size(), truth.size());
  for (size_t k = 0; k < truth.size(); ++k) {
    const auto& g = data.ground_truth()[k];
    EXPECT_EQ(g.t_ns, truth[k].t_ns);
    EXPECT_EQ(g.T_world_body.translation(), truth[k].T_world_body.translation());
    EXPECT_TRUE(g.T_world_body.linear().isApprox(truth[k].T_world_body.linear(), 1e-14)) << k;
    EXPECT_EQ(g.v_world, truth[k].v_world);
    EXPECT_EQ(g.gyro_bias, truth[k].gyro_bias);
    EXPECT_EQ(g.accel_bias, truth[k].accel_bias);
  }
  const slam::StereoCalibration& cal = data.calibration();
  EXPECT_EQ(cal.width, rig.width);
  EXPECT_EQ(cal.height, rig.height);
  EXPECT_DOUBLE_EQ(cal.fx(), rig.fx);
  EXPECT_DOUBLE_EQ(cal.cx(), rig.Camera().cx);
  EXPECT_NEAR(cal.baseline_m, rig.baseline_m, 1e-15);
  EXPECT_TRUE(cal.T_body_cam.matrix().isApprox(rig.T_body_left().matrix(), 1e-15));
  EXPECT_DOUBLE_EQ(data.imu_noise().gyro_noise_density, imu_config.gyro_noise_density);
  EXPECT_DOUBLE_EQ(data.imu_noise().accel_random_walk, imu_config.accel_random_walk);
  EXPECT_DOUBLE_EQ(data.camera_rate_hz(), 10.0);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A dataset that declares its own body frame B (the IMU 0.35 m off it, turned 90° in yaw and
// tilted): the files say so (imu0 T_BS, camera T_BS, ground truth of B), and the reader gives the
// SLAM the IMU's frame back: the rig's camera pose in the IMU and the IMU's own exact states.
TEST(EurocRoundTrip, DeclaredBodyFrameIsUndoneByTheReader) {
  const std::string dir = TempDir("euroc_body");
  const StereoRigConfig rig = SmallRig();
  ImuConfig imu_config;
  imu_config.dataset_body.imu_position_m = Eigen::Vector3d(0.2, -0.25, 0.15);
  imu_config.dataset_body.imu_roll_rad = 0.2;
  imu_config.dataset_body.imu_pitch_rad = -0.3;
  imu_config.dataset_body.imu_yaw_rad = M_PI / 2;
  const Eigen::Isometry3d T_body_imu = imu_config.dataset_body.T_body_imu();
  const terrain::Heightfield ground = motion_test::MakeGround(motion_test::Undulating);
  const Trajectory trajectory(motion_test::RealisticPath(), ground);
  std::vector<GroundTruthState> truth;  // of the IMU, at 200 Hz over the first 12 s (line, arc)
  for (int64_t t_ns = 0; t_ns <= 12000000000LL; t_ns += 5000000LL) {
    const BodyState b = trajectory.At(t_ns);
    truth.push_back({t_ns, b.T_world_body, b.v_world, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), b.omega_body});
  }
  {
    EurocWriter writer(dir, rig, 10.0, imu_config);
    cv::Mat image(rig.height, rig.width, CV_8UC1, cv::Scalar(128));
    writer.AddStereoFrame(0, image, image);
    writer.AddStereoFrame(100000000LL, image, image);
    std::vector<ImuMeasurement> imu(truth.size());
    for (size_t k = 0; k < truth.size(); ++k) imu[k].t_ns = truth[k].t_ns;
    writer.WriteImu(imu);
    writer.WriteGroundTruth(truth);
  }
  // What the files say: B, not the IMU.
  const slam::io::EurocCamera cam0 = slam::io::ReadEurocCameraYaml(dir + "/mav0/cam0/sensor.yaml");
  EXPECT_LT((cam0.T_body_cam.matrix() - (T_body_imu * rig.T_body_left()).matrix()).norm(), 1e-12);
  EXPECT_LT((slam::io::ReadEurocImuYaml(dir + "/mav0/imu0/sensor.yaml").T_body_imu.matrix() - T_body_imu.matrix()).norm(),
            1e-15);
  const std::string csv = ReadText(dir + "/mav0/state_groundtruth_estimate0/data.csv");
  const Eigen::Vector3d p_body0 = (truth[0].T_world_body * T_body_imu.inverse()).translation();
  EXPECT_NE(csv.find("\n0," + FormatExact(p_body0.x()) + ","), std::string::npos) << "the file holds B's position";
  EXPECT_GT((p_body0 - truth[0].T_world_body.translation()).norm(), 0.3);

  // What the reader gives the SLAM: the IMU.
  const slam::io::EurocDataset data = slam::io::EurocDataset::Open(dir);
  EXPECT_LT((data.calibration().T_body_cam.matrix() - rig.T_body_left().matrix()).norm(), 1e-12);
  ASSERT_EQ(data.ground_truth().size(), truth.size());
  double worst_velocity = 0.0, fastest_lever = 0.0;
  for (size_t k = 0; k < truth.size(); ++k) {
    SCOPED_TRACE(k);
    const auto& g = data.ground_truth()[k];
    EXPECT_LT((g.T_world_body.matrix() - truth[k].T_world_body.matrix()).norm(), 1e-12);
    worst_velocity = std::max(worst_velocity, (g.v_world - truth[k].v_world).norm());
    const Eigen::Vector3d lever = truth[k].omega_body.cross(T_body_imu.inverse().translation());
    fastest_lever = std::max(fastest_lever, lever.norm());
  }
  // ω from differences of the orientation at 200 Hz: ~1 % of ω under the ride vibration.
  EXPECT_LT(worst_velocity, 5e-4);
  EXPECT_GT(fastest_lever, 0.02) << "the path turns: the lever-arm velocity is not negligible";
}

// Genuine EuRoC sensor.yaml files have no "%YAML:1.0" line, so yaml-cpp/PyYAML readers take them
// as they are and OpenCV-based readers prepend the header; check both views of the file.
TEST(EurocRoundTrip, SensorYamlHasEveryEurocFieldForOpenCvReaders) {
  const std::string dir = TempDir("euroc_fields");
  EurocWriter writer(dir, SmallRig(), 10.0, ImuConfig{});
  const std::string cam_text = ReadText(dir + "/mav0/cam1/sensor.yaml");
  EXPECT_EQ(cam_text.rfind("# General sensor definitions.\nsensor_type: camera\n", 0), 0u) << cam_text;
  cv::FileStorage cam("%YAML:1.0\n" + cam_text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  ASSERT_TRUE(cam.isOpened());
  EXPECT_EQ(static_cast<std::string>(cam["sensor_type"]), "camera");
  EXPECT_EQ(static_cast<std::string>(cam["camera_model"]), "pinhole");
  EXPECT_EQ(static_cast<std::string>(cam["distortion_model"]), "radial-tangential");
  EXPECT_EQ(static_cast<int>(cam["T_BS"]["rows"]), 4);
  EXPECT_EQ(cam["T_BS"]["data"].size(), 16u);
  EXPECT_EQ(cam["intrinsics"].size(), 4u);
  EXPECT_EQ(cam["resolution"].size(), 2u);
  EXPECT_EQ(cam["distortion_coefficients"].size(), 4u);
  EXPECT_DOUBLE_EQ(static_cast<double>(cam["rate_hz"]), 10.0);
  EXPECT_FALSE(cam["comment"].empty());
  cv::FileStorage imu("%YAML:1.0\n" + ReadText(dir + "/mav0/imu0/sensor.yaml"),
                      cv::FileStorage::READ | cv::FileStorage::MEMORY);
  ASSERT_TRUE(imu.isOpened());
  for (const char* key : {"gyroscope_noise_density", "gyroscope_random_walk",
                          "accelerometer_noise_density", "accelerometer_random_walk", "rate_hz"}) {
    EXPECT_GT(static_cast<double>(imu[key]), 0.0) << key;
  }
}

TEST(EurocRoundTrip, DistortedCameraIsNotCalledRectified) {
  StereoRigConfig rig = SmallRig();
  EXPECT_NE(CameraSensorYaml(rig, 0, 10.0).find("(rectified)"), std::string::npos);
  rig.k1 = -0.05;
  const std::string text = CameraSensorYaml(rig, 0, 10.0);
  EXPECT_EQ(text.find("(rectified)"), std::string::npos) << text;
  EXPECT_NE(text.find("distortion_coefficients: [-0.05, 0, 0, 0]"), std::string::npos) << text;
}

TEST(OrbSlam3Settings, OpenCvReadsTheRigAndImu) {
  const StereoRigConfig rig = SmallRig();
  const ImuConfig imu;
  cv::FileStorage fs(OrbSlam3SettingsText(rig, 10.0, imu), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  ASSERT_TRUE(fs.isOpened());
  EXPECT_EQ(static_cast<std::string>(fs["Camera.type"]), "PinHole");
  EXPECT_DOUBLE_EQ(static_cast<double>(fs["Camera1.fx"]), rig.fx);
  EXPECT_EQ(static_cast<int>(fs["Camera.width"]), rig.width);
  cv::Mat T_c1_c2, T_b_c1;
  fs["Stereo.T_c1_c2"] >> T_c1_c2;
  fs["IMU.T_b_c1"] >> T_b_c1;
  ASSERT_EQ(T_c1_c2.rows, 4);
  EXPECT_NEAR(T_c1_c2.at<float>(0, 3), rig.baseline_m, 1e-7) << "right camera at +x of the left";
  EXPECT_NEAR(T_b_c1.at<float>(2, 3), rig.T_body_left().translation().z(), 1e-6);
  EXPECT_DOUBLE_EQ(static_cast<double>(fs["IMU.NoiseGyro"]), imu.gyro_noise_density);
  EXPECT_DOUBLE_EQ(static_cast<double>(fs["IMU.Frequency"]), imu.rate_hz);
}

TEST(OrbSlam3Settings, CameraFpsIsAnIntegerEvenForAFractionalRate) {
  const StereoRigConfig rig = SmallRig();
  for (double rate : {7.5, 10.0, 0.4}) {
    cv::FileStorage fs(OrbSlam3SettingsText(rig, rate, ImuConfig{}), cv::FileStorage::READ | cv::FileStorage::MEMORY);
    ASSERT_TRUE(fs.isOpened()) << rate;
    EXPECT_TRUE(fs["Camera.fps"].isInt()) << rate << " Hz: ORB-SLAM3 aborts unless Camera.fps is an integer";
    EXPECT_EQ(static_cast<int>(fs["Camera.fps"]), std::max(1, static_cast<int>(std::lround(rate)))) << rate;
  }
  EXPECT_NE(OrbSlam3SettingsText(rig, 7.5, ImuConfig{}).find("7.5 Hz"), std::string::npos) << "the true rate is stated";
}

TEST(DepthExr, RoundTripIsExact) {
  const std::string dir = TempDir("depth");
  std::filesystem::create_directories(dir);
  cv::Mat depth(17, 23, CV_32FC1);
  cv::RNG(5).fill(depth, cv::RNG::UNIFORM, 0.0, 30.0);
  depth.at<float>(3, 4) = 0.0f;
  WriteDepthExr(dir + "/d.exr", depth);
  const cv::Mat back = ReadDepthExr(dir + "/d.exr");
  ASSERT_EQ(back.size(), depth.size());
  EXPECT_EQ(cv::norm(back, depth, cv::NORM_INF), 0.0);
  EXPECT_THROW(ReadDepthExr(dir + "/missing.exr"), std::runtime_error);
}

}  // namespace
}  // namespace regolith::sim
