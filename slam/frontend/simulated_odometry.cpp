#include "slam/frontend/simulated_odometry.h"

#include <cmath>
#include <sstream>

namespace regolith::slam {
namespace {

bool Fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}

uint64_t Mix64(uint64_t z) {  // SplitMix64 finaliser
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Deterministic normal draws from (seed, stream, index), independent of the std library.
class StreamRng {
 public:
  StreamRng(uint64_t seed, const char* stream, uint64_t index) {
    uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a of the stream name
    for (const char* c = stream; *c; ++c) h = (h ^ static_cast<uint8_t>(*c)) * 0x100000001b3ULL;
    state_ = Mix64(Mix64(seed ^ h) + index);
  }
  double Uniform() { return static_cast<double>(Mix64(state_ += 0x9e3779b97f4a7c15ULL) >> 11) * 0x1.0p-53; }
  double Normal() {  // Box–Muller
    const double u1 = 1.0 - Uniform(), u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  uint64_t state_ = 0;
};

Eigen::Isometry3d Interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  T.translation() = (1.0 - s) * a.translation() + s * b.translation();
  return T;
}

}  // namespace

bool SimulatedOdometryConfig::IsValid(std::string* why) const {
  const double sigmas[] = {sigma_yaw_rad_sqrt_m, sigma_roll_pitch_rad_sqrt_m, sigma_xy_m_sqrt_m,
                           sigma_z_m_sqrt_m};
  for (double s : sigmas)
    if (!(s >= 0.0 && std::isfinite(s)))
      return Fail(why, "simulated_odometry: every sigma must be finite and >= 0, got " + std::to_string(s));
  return true;
}

SimulatedOdometry::SimulatedOdometry(const SimulatedOdometryConfig& config) : config_(config) {
  std::string why;
  if (!config_.IsValid(&why)) throw std::invalid_argument(why);
}

void SimulatedOdometry::AddGroundTruth(int64_t t_ns, const Eigen::Isometry3d& T_world_body) {
  ground_truth_[t_ns] = T_world_body;
}

OdometryEstimate SimulatedOdometry::ProcessFrame(const StereoFrame& frame) {
  OdometryEstimate out;
  out.t_ns = frame.t_ns;
  auto hi = ground_truth_.lower_bound(frame.t_ns);
  if (hi != ground_truth_.end() && hi->first == frame.t_ns) return Update(frame.t_ns, hi->second);
  if (hi == ground_truth_.end() || hi == ground_truth_.begin()) {
    std::ostringstream os;
    os << "simulated odometry: no ground truth around t_ns=" << frame.t_ns << " ("
       << ground_truth_.size() << " poses fed)";
    out.reason = os.str();
    return out;
  }
  const auto lo = std::prev(hi);
  const double s = static_cast<double>(frame.t_ns - lo->first) / static_cast<double>(hi->first - lo->first);
  return Update(frame.t_ns, Interpolate(lo->second, hi->second, s));
}

OdometryEstimate SimulatedOdometry::Update(int64_t t_ns, const Eigen::Isometry3d& T_world_body) {
  OdometryEstimate out;
  out.t_ns = t_ns;
  if (started_ && t_ns <= last_t_ns_) {
    std::ostringstream os;
    os << "simulated odometry: t_ns=" << t_ns << " does not follow the last frame " << last_t_ns_;
    out.reason = os.str();
    return out;
  }
  if (started_) {
    const double ds = (T_world_body.translation() - T_gt_last_.translation()).norm();
    distance_m_ += ds;
    Vector6d sigma_sq;  // per metre, [roll, pitch, yaw, x, y, z] in the body frame
    const double rp = config_.sigma_roll_pitch_rad_sqrt_m, yaw = config_.sigma_yaw_rad_sqrt_m;
    const double xy = config_.sigma_xy_m_sqrt_m, z = config_.sigma_z_m_sqrt_m;
    sigma_sq << rp * rp, rp * rp, yaw * yaw, xy * xy, xy * xy, z * z;
    StreamRng rng(config_.seed, "simulated_odometry", static_cast<uint64_t>(frame_index_));
    Vector6d w;
    for (int i = 0; i < 6; ++i) w[i] = std::sqrt(sigma_sq[i] * ds) * rng.Normal();
    if (!w.isZero(0.0)) D_ = D_ * ExpSE3(Adjoint(T_world_body) * w);  // skip: exact GT at zero drift
    const Eigen::Isometry3d T_est = D_ * T_world_body;
    // First-order propagation of the same model along the estimated increment.
    const UncertainPose step{T_est_last_.inverse() * T_est, Matrix6d(sigma_sq.asDiagonal()) * ds};
    cov_ = Compose({T_est_last_, cov_}, step).cov;
  }
  started_ = true;
  ++frame_index_;
  last_t_ns_ = t_ns;
  T_gt_last_ = T_world_body;
  T_est_last_ = D_ * T_world_body;
  out.valid = true;
  out.T_odom_body = T_est_last_;
  out.cov = cov_;
  // The odometry frame is gravity aligned by construction, so gravity is -z of the odom frame.
  out.gravity_body = T_est_last_.linear().transpose() * -Eigen::Vector3d::UnitZ();
  return out;
}

}  // namespace regolith::slam
