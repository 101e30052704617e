#pragma once
// Ground-truth body states and their text formats (EuRoC state_groundtruth_estimate0, TUM).
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace regolith::sim {

struct GroundTruthState {
  int64_t t_ns = 0;
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();     ///< [m/s]
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();   ///< [rad/s]
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  ///< [m/s²]
  /// Angular velocity in the body frame [rad/s]. Not a column of the file: it moves the velocity
  /// to another origin when a dataset declares its own body frame (DatasetBodyFrame).
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();
};

/// EuRoC state_groundtruth_estimate0/data.csv: t [ns], p, q (w, x, y, z), v, b_w, b_a.
void WriteEurocGroundTruthCsv(const std::string& path, const std::vector<GroundTruthState>& states);
/// TUM trajectory: "t x y z qx qy qz qw" with t in seconds.
void WriteTumTrajectory(const std::string& path, const std::vector<int64_t>& t_ns,
                        const std::vector<Eigen::Isometry3d>& T_world_body);

/// Seconds "S.NNNNNNNNN" written from the integer nanoseconds (never through a double), with a
/// leading '-' for negative stamps: -5 -> "-0.000000005" (TUM and KITTI times.txt).
std::string SecondsText(int64_t t_ns);

/// Shortest "%.*g" text that reads back to the same double (lossless CSV values).
std::string FormatExact(double v);

}  // namespace regolith::sim
