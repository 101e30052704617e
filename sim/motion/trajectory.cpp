// The timed trajectory: each plan step becomes a phase whose pose channels are a quintic
// B-spline in a scalar parameter λ (arc length for drives, yaw for turns), and λ(t) a rest-to-rest
// speed profile. Velocity, acceleration and angular velocity follow by the chain rule:
// q̇ = q'(λ)·λ̇, q̈ = q''(λ)·λ̇² + q'(λ)·λ̈, so pose and IMU come from the same functions.
#include "sim/motion/trajectory.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "sim/motion/path_plan.h"
#include "sim/motion/speed_profile.h"
#include "sim/motion/terrain_follow.h"

namespace regolith::sim {

using motion::Vector6d;

namespace {

struct Phase {
  motion::Step::Kind kind = motion::Step::Kind::kStop;
  int segment = 0;
  double t0 = 0.0;         ///< start time [s]
  double duration = 0.0;   ///< [s]
  double distance0 = 0.0;  ///< path length driven before the phase [m]
  std::optional<motion::SpeedProfile> profile;
  std::optional<motion::QuinticBSpline> spline;
  std::vector<double> piece_start;  ///< kDrive: arc length where each piece starts [m]
  std::vector<int> piece_segment;   ///< kDrive: the path segment of each piece
  Vector6d rest_pose = Vector6d::Zero();  ///< kStop: the constant pose
};

Phase MakeDrive(const motion::Step& step, const PathConfig& config,
                const terrain::Heightfield& ground) {
  Phase phase;
  std::vector<double>& start = phase.piece_start;
  double length = 0.0, max_curvature = 0.0;
  for (const motion::Piece& piece : step.pieces) {
    start.push_back(length);
    phase.piece_segment.push_back(piece.segment);
    length += piece.length;
    max_curvature = std::max(max_curvature, std::abs(piece.curvature));
  }
  // One cruise speed per drive: the yaw rate in its tightest arc stays within the limit.
  double speed = config.speed_mps;
  if (max_curvature > 0.0) speed = std::min(speed, config.max_yaw_rate_rps / max_curvature);
  phase.profile.emplace(length, speed, config.max_accel_mps2);
  const auto pose = [&](double s) {
    const size_t k = std::upper_bound(start.begin(), start.end(), s) - start.begin() - 1;
    const motion::Piece& piece = step.pieces[k];
    const double local = std::min(s - start[k], piece.length);
    return motion::RestingPose(ground, config, piece.PointAt(local),
                               piece.HeadingAt(local) + piece.heading_offset,
                               motion::SegmentName(config, piece.segment));
  };
  const int intervals = std::max(1, static_cast<int>(std::ceil(length / config.smoothing_m)));
  phase.spline.emplace(length, intervals, pose);
  return phase;
}

Phase MakeTurn(const motion::Step& step, const PathConfig& config,
               const terrain::Heightfield& ground, const std::string& where) {
  const double angle = std::abs(step.yaw_to - step.yaw_from);
  const double sign = step.yaw_to > step.yaw_from ? 1.0 : -1.0;
  Phase phase;
  phase.profile.emplace(angle, config.max_yaw_rate_rps, config.max_yaw_accel_rps2);
  const auto pose = [&](double yaw) {
    return motion::RestingPose(ground, config, step.position, step.yaw_from + sign * yaw, where);
  };
  // Knots so that the wheels move a fifth of smoothing_m between them: roll and pitch vary as
  // sinusoids of yaw here, which coarser knots would visibly flatten.
  const double wheel_radius = 0.5 * std::hypot(config.wheelbase_m, config.track_m);
  const int intervals =
      std::max(1, static_cast<int>(std::ceil(5.0 * angle * wheel_radius / config.smoothing_m)));
  phase.spline.emplace(angle, intervals, pose);
  return phase;
}

}  // namespace

struct Trajectory::Impl {
  PathConfig config;
  std::vector<Phase> phases;
  double duration = 0.0;
};

Trajectory::Trajectory(const PathConfig& config, const terrain::Heightfield& ground)
    : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument(why);
  if (ground.nx < 2 || ground.ny < 2 || ground.z.size() != static_cast<size_t>(ground.nx) * ground.ny) {
    throw std::invalid_argument("path: the terrain heightfield is empty or inconsistent");
  }
  impl_->config = config;
  double t = 0.0, distance = 0.0;
  for (const motion::Step& step : motion::PlanPath(config)) {
    const std::string where = motion::SegmentName(config, step.segment);
    Phase phase;
    if (step.kind == motion::Step::Kind::kDrive) {
      phase = MakeDrive(step, config, ground);
    } else if (step.kind == motion::Step::Kind::kTurn) {
      phase = MakeTurn(step, config, ground, where);
    } else {
      phase.rest_pose = motion::RestingPose(ground, config, step.position, step.yaw_from, where);
    }
    phase.kind = step.kind;
    phase.segment = step.segment;
    phase.t0 = t;
    phase.duration = phase.profile ? phase.profile->duration() : step.duration_s;
    phase.distance0 = distance;
    if (step.kind == motion::Step::Kind::kDrive) distance += phase.spline->length();
    t += phase.duration;
    impl_->phases.push_back(std::move(phase));
  }
  impl_->duration = t;
}

Trajectory::~Trajectory() = default;
Trajectory::Trajectory(Trajectory&&) noexcept = default;
Trajectory& Trajectory::operator=(Trajectory&&) noexcept = default;

double Trajectory::duration_s() const { return impl_->duration; }
int64_t Trajectory::duration_ns() const { return std::llround(impl_->duration * 1e9); }
const PathConfig& Trajectory::config() const { return impl_->config; }

namespace {
const Phase& PhaseAt(const std::vector<Phase>& phases, double t) {
  const auto it = std::upper_bound(phases.begin(), phases.end(), t,
                                   [](double time, const Phase& p) { return time < p.t0; });
  return it == phases.begin() ? phases.front() : *(it - 1);
}
}  // namespace

BodyState Trajectory::At(int64_t t_ns) const {
  const double t = std::clamp(t_ns * 1e-9, 0.0, impl_->duration);
  const Phase& phase = PhaseAt(impl_->phases, t);
  Vector6d q = phase.rest_pose, dq = Vector6d::Zero(), ddq = Vector6d::Zero();
  double lambda = 0.0;
  if (phase.spline) {
    const motion::ProfileSample s = phase.profile->At(t - phase.t0);
    lambda = s.value;
    Vector6d d1, d2;
    phase.spline->Evaluate(s.value, &q, &d1, &d2);
    dq = d1 * s.rate;
    ddq = d2 * (s.rate * s.rate) + d1 * s.accel;
  }
  BodyState state;
  state.t_ns = t_ns;
  state.T_world_body.setIdentity();
  state.T_world_body.linear() = motion::RotationZYX(q[motion::kYaw], q[motion::kPitch], q[motion::kRoll]);
  state.T_world_body.translation() = q.head<3>();
  state.v_world = dq.head<3>();
  state.a_world = ddq.head<3>();
  state.omega_body = motion::OmegaBodyZYX(q, dq);
  state.segment = phase.segment;
  if (!phase.piece_start.empty()) {
    const auto it = std::upper_bound(phase.piece_start.begin(), phase.piece_start.end(), lambda);
    state.segment = phase.piece_segment[std::max<long>(0, it - phase.piece_start.begin() - 1)];
  }
  return state;
}

double Trajectory::DistanceAt(int64_t t_ns) const {
  const double t = std::clamp(t_ns * 1e-9, 0.0, impl_->duration);
  const Phase& phase = PhaseAt(impl_->phases, t);
  if (phase.kind != motion::Step::Kind::kDrive) return phase.distance0;
  return phase.distance0 + phase.profile->At(t - phase.t0).value;
}

}  // namespace regolith::sim
