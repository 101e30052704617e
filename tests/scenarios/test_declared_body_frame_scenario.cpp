// A dataset written with a declared body frame (imu0 T_BS not the identity, as on a real rig)
// runs through `regolith odometry`'s VIO exactly as the same dataset written in the IMU frame:
// the reader moves the cameras and the ground truth to the IMU. Rendered lab drive with IMU
// noise, a stationary start and a turn (label scenario: two renders and two VIO runs, ~25 s).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "scenarios/dataset_odometry.h"
#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "slam/io/euroc_reader.h"

namespace regolith::scenarios {
namespace fs = std::filesystem;
namespace {

const char* kDrive = R"(name: declared_body
seed: 9
terrain: {preset: lab, size_m: 8, resolution_m: 0.04}
rig: {width: 344, height: 256, fx: 290, rate_hz: 5}
imu: {rate_hz: 200}
path:
  start: [-1.5, -1.5]
  speed_mps: 0.3
  max_yaw_rate_dps: 30
  segments:
    - stop: {duration_s: 2}
    - line: {to: [0, -1.5]}
    - arc: {radius_m: 1.0, angle_deg: 60}
lighting: [{from_s: 0, sun_azimuth_deg: 120, sun_elevation_deg: 45}]
)";

std::string TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("regolith_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

struct Written {
  slam::io::EurocDataset dataset;
  OdometryRunResult vio;
};

Written SimulateAndRun(const Scenario& s, const std::string& dir) {
  SimulateOptions options;
  options.compute_overlap = false;
  options.write_kitti = false;
  options.write_depth = false;
  SimulateToDataset(s, dir, options);
  slam::io::EurocDataset dataset = slam::io::EurocDataset::Open(dir);
  OdometryRunResult vio = RunVioOnDataset(dataset, SlamSettings{}, 0, nullptr);
  return {std::move(dataset), std::move(vio)};
}

TEST(DeclaredBodyFrame, VioOnItEqualsVioOnTheImuFrameDataset) {
  const Scenario imu_frame = ParseScenarioText(kDrive, "declared_body.yaml");
  Scenario declared = imu_frame;
  declared.imu.dataset_body.imu_position_m = Eigen::Vector3d(0.25, -0.2, 0.3);
  declared.imu.dataset_body.imu_roll_rad = 0.1;
  declared.imu.dataset_body.imu_yaw_rad = -M_PI / 2;
  const Written a = SimulateAndRun(imu_frame, TempDir("body_imu"));
  const Written b = SimulateAndRun(declared, TempDir("body_declared"));

  ASSERT_EQ(a.dataset.ground_truth().size(), b.dataset.ground_truth().size());
  for (size_t k = 0; k < a.dataset.ground_truth().size(); ++k) {
    const auto& ga = a.dataset.ground_truth()[k];
    const auto& gb = b.dataset.ground_truth()[k];
    ASSERT_LT((ga.T_world_body.matrix() - gb.T_world_body.matrix()).norm(), 1e-9) << k;
    // The lever-arm velocity uses ω from differences of the orientation (~1 % of ω here).
    ASSERT_LT((ga.v_world - gb.v_world).norm(), 3e-3) << k;
  }
  EXPECT_LT((a.dataset.calibration().T_body_cam.matrix() - b.dataset.calibration().T_body_cam.matrix()).norm(), 1e-9);

  ASSERT_GT(a.vio.rows.size(), 20u) << "the VIO initialised and tracked";
  ASSERT_EQ(a.vio.rows.size(), b.vio.rows.size());
  double worst_m = 0.0;
  for (size_t k = 0; k < a.vio.rows.size(); ++k) {
    ASSERT_EQ(a.vio.rows[k].t_ns, b.vio.rows[k].t_ns);
    worst_m = std::max(worst_m, (a.vio.rows[k].T_odom_body.translation() - b.vio.rows[k].T_odom_body.translation()).norm());
  }
  // Not bit-equal: on a loaded machine the VIO's result moves by float rounding (3.0 mm on this
  // drive, 2026-12-23, the same dataset giving one trajectory idle and another under two busy
  // cores; the source, some parallel floating-point order, is not found yet). A T_BS handled
  // wrongly moves it by the 0.25-0.4 m lever arm or the 90° yaw.
  EXPECT_LT(worst_m, 1e-2) << "the same estimate from both trees";
  // And the VIO tracked: the IMU-frame run ends within 10 cm of the IMU's true pose (the declared
  // tree's run is within 1 cm of it, above).
  const auto& last = a.vio.rows.back();
  const auto& gt = a.dataset.ground_truth();
  const auto truth = std::min_element(gt.begin(), gt.end(), [&](const auto& x, const auto& y) {
    return std::llabs(x.t_ns - last.t_ns) < std::llabs(y.t_ns - last.t_ns);
  });
  EXPECT_LT((last.T_odom_body.translation() - truth->T_world_body.translation()).norm(), 0.1);
}

}  // namespace
}  // namespace regolith::scenarios
