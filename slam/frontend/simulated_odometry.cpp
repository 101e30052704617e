#include "slam/frontend/simulated_odometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "slam/common/random.h"

namespace regolith::slam {
namespace {

/// Per-metre variances of the body-frame increment, [roll, pitch, yaw, x, y, z].
Vector6d StepVariancePerMetre(const SimulatedOdometryConfig& c) {
  const double rp = c.sigma_roll_pitch_rad_sqrt_m, yaw = c.sigma_yaw_rad_sqrt_m;
  const double xy = c.sigma_xy_m_sqrt_m, z = c.sigma_z_m_sqrt_m;
  Vector6d v;
  v << rp * rp, rp * rp, yaw * yaw, xy * xy, xy * xy, z * z;
  return v;
}

Eigen::Isometry3d Interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  T.translation() = (1.0 - s) * a.translation() + s * b.translation();
  return T;
}

}  // namespace

SimulatedOdometry::SimulatedOdometry(const SimulatedOdometryConfig& config) : config_(config) {
  std::string why;
  if (!config_.IsValid(&why)) throw std::invalid_argument("SimulatedOdometry: simulated_odometry." + why);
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
  double ds = 0.0;
  if (started_) {
    ds = (T_world_body.translation() - T_gt_last_.translation()).norm();
    distance_m_ += ds;
    const Vector6d sigma_sq = StepVariancePerMetre(config_);
    StreamRng rng(config_.seed, "simulated_odometry", static_cast<uint64_t>(frame_index_));
    Vector6d w;
    for (int i = 0; i < 6; ++i) w[i] = std::sqrt(sigma_sq[i] * ds) * rng.Normal();
    if (!w.isZero(0.0)) D_ = D_ * ExpSE3(Adjoint(T_world_body) * w);  // skip: exact GT at zero drift
    if (!D_.matrix().isIdentity(0.0)) DecayTilt(T_world_body, TiltDecay(ds));
  }
  started_ = true;
  ++frame_index_;
  last_t_ns_ = t_ns;
  T_gt_last_ = T_world_body;
  T_est_last_ = D_ * T_world_body;
  history_.push_back({t_ns, T_est_last_, ds, Matrix6d::Zero()});
  if (history_.size() > 1) {
    const Transition step = StepTransition(history_.size() - 1);
    cov_ = step.F * cov_ * step.F.transpose() + step.N;
    cov_ = 0.5 * (cov_ + cov_.transpose());
  }
  history_.back().cov = cov_;
  out.valid = true;
  out.T_odom_body = T_est_last_;
  out.cov = cov_;
  // The odometry frame is gravity aligned by construction, so gravity is -z of the odom frame.
  out.gravity_body = T_est_last_.linear().transpose() * -Eigen::Vector3d::UnitZ();
  return out;
}

// a = σ_s/√(σ_s² + σ_rp²·Δs): the stationary variance σ_s² of δθ ← a·(δθ + w) is exact for any step.
double SimulatedOdometry::TiltDecay(double ds_m) const {
  const double s2 = std::pow(config_.roll_pitch_stationary_sigma_rad, 2);
  const double q = std::pow(config_.sigma_roll_pitch_rad_sqrt_m, 2) * ds_m;
  return s2 + q > 0.0 ? std::sqrt(s2 / (s2 + q)) : 1.0;
}

// Scales the world-frame tilt (x, y) of the attitude error by a, keeping the position: the
// attitude is corrected about the body origin, as a gravity update of a VIO would.
void SimulatedOdometry::DecayTilt(const Eigen::Isometry3d& T_world_body, double a) {
  if (a == 1.0) return;
  Eigen::Isometry3d T_est = D_ * T_world_body;
  Vector3d dtheta = LogSO3(T_world_body.linear() * T_est.linear().transpose());  // R_gt = Exp(δθ)·R_est
  dtheta.head<2>() *= a;
  T_est.linear() = ExpSO3(-dtheta) * T_world_body.linear();
  D_ = T_est * T_world_body.inverse();
}

SimulatedOdometry::Transition SimulatedOdometry::StepTransition(size_t k) const {
  const Frame& prev = history_[k - 1];
  const Frame& cur = history_[k];
  const double a = TiltDecay(cur.ds_m);
  const Matrix3d R = cur.T_odom_body.linear();
  Matrix6d G = Matrix6d::Identity();
  G.topLeftCorner<3, 3>() = R.transpose() * Eigen::Vector3d(a, a, 1.0).asDiagonal() * R;
  const Matrix6d Q = StepVariancePerMetre(config_).asDiagonal();
  Transition t;
  t.F = G * Adjoint((prev.T_odom_body.inverse() * cur.T_odom_body).inverse());
  t.N = G * Q * cur.ds_m * G.transpose();
  return t;
}

OdometryMotion SimulatedOdometry::MotionSince(int64_t t_from_ns) const {
  OdometryMotion out;
  out.t_from_ns = t_from_ns;
  const auto it = std::lower_bound(history_.begin(), history_.end(), t_from_ns,
                                   [](const Frame& f, int64_t t) { return f.t_ns < t; });
  if (it == history_.end() || it->t_ns != t_from_ns) {
    out.reason = "simulated odometry: no frame at t_ns=" + std::to_string(t_from_ns);
    return out;
  }
  const size_t from = static_cast<size_t>(it - history_.begin()), last = history_.size() - 1;
  if (!cache_.valid || cache_.from != from || cache_.upto > last) cache_ = MotionCache{from, from, true};
  for (size_t k = cache_.upto + 1; k <= last; ++k) {
    const Transition step = StepTransition(k);
    cache_.Phi = step.F * cache_.Phi;
    cache_.N = step.F * cache_.N * step.F.transpose() + step.N;
  }
  cache_.upto = last;
  const Frame& f = history_[from];
  const Eigen::Isometry3d T = f.T_odom_body.inverse() * history_[last].T_odom_body;
  const Matrix6d B = cache_.Phi - Adjoint(T.inverse());  // zero for a pure random walk
  out.valid = true;
  out.t_to_ns = history_[last].t_ns;
  out.T_from_to.T = T;
  out.T_from_to.cov = B * f.cov * B.transpose() + cache_.N;
  out.T_from_to.cov = 0.5 * (out.T_from_to.cov + out.T_from_to.cov.transpose());
  return out;
}

}  // namespace regolith::slam
