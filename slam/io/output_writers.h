#pragma once
// Writers of the SLAM core's own outputs (DESIGN.md §4 io/): TUM trajectories and PLY clouds.
// Every writer throws std::runtime_error naming the path when it cannot be written.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace regolith::slam::io {

struct StampedPose {
  int64_t t_ns = 0;
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
};

/// TUM format: "t[s] x y z qx qy qz qw" per line, time in seconds with ns precision.
void WriteTum(const std::string& path, const std::vector<StampedPose>& poses);
/// Reads a TUM file (ours, or another system's: stamps in seconds or integer nanoseconds);
/// throws naming file and line for a short line, a bad stamp or a non-finite pose.
std::vector<StampedPose> ReadTum(const std::string& path);

struct ColoredPoint {
  Eigen::Vector3f p;       ///< [m]
  uint8_t grey = 128;      ///< written as r = g = b
};

/// Binary little-endian PLY with x y z (float) and red green blue (uchar).
void WritePly(const std::string& path, const std::vector<ColoredPoint>& points);

}  // namespace regolith::slam::io
