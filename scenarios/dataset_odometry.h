#pragma once
// `regolith odometry`: the stereo VIO alone over a EuRoC/ASL dataset (no submaps, no loop
// closing), for measuring the front end by itself.
#include <functional>
#include <string>
#include <vector>

#include "scenarios/slam_config_yaml.h"
#include "slam/io/euroc_reader.h"
#include "slam/io/output_writers.h"

namespace regolith::scenarios {

struct OdometryRow {  ///< one valid estimate
  int64_t t_ns = 0;
  Eigen::Isometry3d T_odom_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();    ///< [m/s], odometry frame
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();   ///< [rad/s]
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  ///< [m/s²]
  Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
};

struct OdometryRunResult {
  std::vector<OdometryRow> rows;
  struct Loss {
    int64_t t_ns = 0;
    std::string reason;
  };
  std::vector<Loss> losses;  ///< every tracking loss, in order
  int frames = 0;
  int invalid = 0;         ///< frames without an estimate (initialising or lost)
  double wall_s = 0.0;
  double odometry_s = 0.0;  ///< time inside VioOdometry::ProcessFrame [s]
};

/// Runs VioOdometry (settings.vio) over the first max_frames frames (0 = all). Throws
/// std::invalid_argument when the dataset's IMU does not cover its frames.
OdometryRunResult RunVioOnDataset(const slam::io::EurocDataset& dataset, const SlamSettings& settings, int max_frames,
                                  const std::function<void(int, int)>& progress);
/// OUT/trajectory.tum, OUT/biases.csv (t_ns, v, b_g, b_a), OUT/losses.csv, OUT/config.yaml.
void WriteOdometryOutputs(const OdometryRunResult& run, const SlamSettings& settings, const std::string& out_dir);

}  // namespace regolith::scenarios
