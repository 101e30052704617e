#include "sim/export/ground_truth.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace regolith::sim {
namespace {

std::ofstream OpenOrThrow(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  return out;
}

void CloseOrThrow(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace

std::string FormatExact(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[40];
  for (int precision = 9; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

void WriteEurocGroundTruthCsv(const std::string& path, const std::vector<GroundTruthState>& states) {
  std::ofstream out = OpenOrThrow(path);
  // The header EuRoC itself writes (with its spaces after the commas).
  out << "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
         "q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], "
         "b_w_RS_S_x [rad s^-1], b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], "
         "b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], b_a_RS_S_z [m s^-2]\n";
  for (const auto& s : states) {
    const Eigen::Vector3d p = s.T_world_body.translation();
    const Eigen::Quaterniond q(s.T_world_body.rotation());
    out << s.t_ns;
    for (double v : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(), s.v_world.x(), s.v_world.y(),
                     s.v_world.z(), s.gyro_bias.x(), s.gyro_bias.y(), s.gyro_bias.z(),
                     s.accel_bias.x(), s.accel_bias.y(), s.accel_bias.z()}) {
      out << ',' << FormatExact(v);
    }
    out << '\n';
  }
  CloseOrThrow(out, path);
}

std::string SecondsText(int64_t t_ns) {
  // The magnitude as unsigned, so that INT64_MIN does not overflow on negation.
  const uint64_t mag = t_ns < 0 ? uint64_t{0} - static_cast<uint64_t>(t_ns) : static_cast<uint64_t>(t_ns);
  char text[32];
  std::snprintf(text, sizeof(text), "%s%llu.%09llu", t_ns < 0 ? "-" : "",
                static_cast<unsigned long long>(mag / 1000000000u), static_cast<unsigned long long>(mag % 1000000000u));
  return text;
}

void WriteTumTrajectory(const std::string& path, const std::vector<int64_t>& t_ns,
                        const std::vector<Eigen::Isometry3d>& T_world_body) {
  if (t_ns.size() != T_world_body.size()) {
    throw std::invalid_argument(path + ": " + std::to_string(t_ns.size()) + " times but " +
                                std::to_string(T_world_body.size()) + " poses");
  }
  std::ofstream out = OpenOrThrow(path);
  out << "# timestamp[s] tx ty tz qx qy qz qw\n";
  for (size_t i = 0; i < t_ns.size(); ++i) {
    const Eigen::Vector3d p = T_world_body[i].translation();
    const Eigen::Quaterniond q(T_world_body[i].rotation());
    out << SecondsText(t_ns[i]);
    for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) out << ' ' << FormatExact(v);
    out << '\n';
  }
  CloseOrThrow(out, path);
}

}  // namespace regolith::sim
