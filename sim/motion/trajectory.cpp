// The timed trajectory. Each plan step becomes a phase with a scalar parameter λ (arc length for
// drives, yaw for turns) driven by a rest-to-rest speed profile λ(t). A drive's footprint path
// x(λ), y(λ) is a quintic B-spline of the planned lines and arcs (smoothing their curvature
// steps), its yaw the tangent of that spline; the ground under the wheels along it gives a second
// spline of footprint height, pitch and roll. Time derivatives follow by the chain rule,
// q̇ = q'(λ)·λ̇, q̈ = q''(λ)·λ̇² + q'(λ)·λ̈, so pose and IMU come from the same functions.
#include "sim/motion/trajectory.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "sim/motion/kinematics.h"
#include "sim/motion/path_plan.h"
#include "sim/motion/speed_profile.h"
#include "sim/motion/terrain_follow.h"

namespace regolith::sim {

using motion::Vector6d;
using Spline3 = motion::QuinticBSpline<3>;

namespace {

struct Phase {
  motion::Step::Kind kind = motion::Step::Kind::kStop;
  int segment = 0;
  double t0 = 0.0;         ///< start time [s]
  double duration = 0.0;   ///< [s]
  double distance0 = 0.0;  ///< path length driven before the phase [m]
  std::optional<motion::SpeedProfile> profile;
  std::optional<Spline3> path;    ///< kDrive: footprint x, y [m] and planned heading [rad] of λ
  /// kDrive / kTurn: the contact plane of λ as its height at `position` [m] and its world
  /// gradient ∂z/∂x, ∂z/∂y; the footprint height is z(position) + gradient·(xy − position).
  std::optional<Spline3> ground;
  std::vector<double> piece_start;  ///< kDrive: arc length where each piece starts [m]
  std::vector<int> piece_segment;   ///< kDrive: the path segment of each piece
  double heading_offset = 0.0;      ///< kDrive: body yaw minus path tangent [rad]
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< kTurn: footprint centre; kDrive: start [m]
  double yaw_from = 0.0, turn_sign = 1.0;              ///< kTurn: start yaw [rad], direction
  double wheel0 = 0.0;             ///< wheel travel before the phase [m]
  double wheel_per_lambda = 0.0;   ///< d(wheel travel)/dλ: 1 in drives, the wheel radius in turns [m/λ]
  Vector6d rest_pose = Vector6d::Zero();               ///< kStop: the constant pose channels
};

// Yaw of the smoothed path at λ (tangent + offset), unwrapped next to the planned heading.
double PathYaw(const Phase& phase, const Eigen::Vector3d& g, const Eigen::Vector3d& g1) {
  const double tangent = std::atan2(g1.y(), g1.x()) + phase.heading_offset;
  const double planned = g.z() + phase.heading_offset;
  return planned + std::remainder(tangent - planned, 2.0 * M_PI);
}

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
  phase.heading_offset = step.pieces.front().heading_offset;
  // One cruise speed per drive: the yaw rate in its tightest arc stays within the limit.
  double speed = config.speed_mps;
  if (max_curvature > 0.0) speed = std::min(speed, config.max_yaw_rate_rps / max_curvature);
  phase.profile.emplace(length, speed, config.max_accel_mps2);
  const auto piece_at = [&](double s) {
    const size_t k = std::upper_bound(start.begin(), start.end(), s) - start.begin() - 1;
    return std::make_pair(k, std::min(s - start[k], step.pieces[k].length));
  };
  const auto planned = [&](double s) {
    const auto [k, local] = piece_at(s);
    const Eigen::Vector2d xy = step.pieces[k].PointAt(local);
    return Eigen::Vector3d(xy.x(), xy.y(), step.pieces[k].HeadingAt(local));
  };
  const int intervals = std::max(1, static_cast<int>(std::ceil(length / config.smoothing_m)));
  motion::SplineOptions path_options;
  path_options.exact_end_slopes = true;  // the yaw at both ends is the planned heading
  phase.path.emplace(length, intervals, planned, path_options);
  // The ground is sampled under the smoothed path with its actual yaw. Its plane is kept as
  // height at a fixed point plus gradient, both constant on a plane, so the smoothing is exact there.
  phase.position = step.pieces.front().p0;
  const auto on_ground = [&](double s) {
    Eigen::Vector3d g, g1;
    phase.path->Evaluate(s, &g, &g1, nullptr);
    const std::string where = motion::SegmentName(config, step.pieces[piece_at(s).first].segment);
    Eigen::Vector3d plane = motion::GroundContact(ground, config, g.head<2>(), PathYaw(phase, g, g1), where);
    plane[0] -= plane.tail<2>().dot(g.head<2>() - phase.position);
    return plane;
  };
  phase.ground.emplace(length, intervals, on_ground);
  return phase;
}

Phase MakeTurn(const motion::Step& step, const PathConfig& config,
               const terrain::Heightfield& ground, const std::string& where) {
  const double angle = std::abs(step.yaw_to - step.yaw_from);
  Phase phase;
  phase.position = step.position;
  phase.yaw_from = step.yaw_from;
  phase.turn_sign = step.yaw_to > step.yaw_from ? 1.0 : -1.0;
  phase.profile.emplace(angle, config.max_yaw_rate_rps, config.max_yaw_accel_rps2);
  const auto on_ground = [&](double yaw) {
    return motion::GroundContact(ground, config, step.position, step.yaw_from + phase.turn_sign * yaw, where);
  };
  // Knots so that the wheels move about smoothing_m between them.
  const double wheel_radius = 0.5 * std::hypot(config.wheelbase_m, config.track_m);
  const int intervals =
      std::max(1, static_cast<int>(std::ceil(angle * wheel_radius / config.smoothing_m)));
  phase.ground.emplace(angle, intervals, on_ground);
  return phase;
}

}  // namespace

struct Trajectory::Impl {
  explicit Impl(const PathConfig& c) : config(c), vibration(c.vibration) {}
  PathConfig config;
  RideVibration vibration;
  std::vector<Phase> phases;
  double duration = 0.0;
};

Trajectory::Trajectory(const PathConfig& config, const terrain::Heightfield& ground)
    : impl_() {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument("path." + why);
  impl_ = std::make_unique<Impl>(config);
  if (ground.nx < 2 || ground.ny < 2 || ground.z.size() != static_cast<size_t>(ground.nx) * ground.ny) {
    throw std::invalid_argument("path: the terrain heightfield is empty or inconsistent");
  }
  double t = 0.0, distance = 0.0, wheel = 0.0;
  const double wheel_radius = 0.5 * std::hypot(config.wheelbase_m, config.track_m);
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
    phase.wheel0 = wheel;
    if (step.kind == motion::Step::Kind::kDrive) {
      distance += phase.path->length();
      phase.wheel_per_lambda = 1.0;
    } else if (step.kind == motion::Step::Kind::kTurn) {
      phase.wheel_per_lambda = wheel_radius;  // skid-steering: the wheels roll their arc
    }
    if (phase.profile) wheel += phase.wheel_per_lambda * phase.profile->At(phase.profile->duration()).value;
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

namespace {

// Pose channels (kinematics.h order) and their derivatives with respect to λ at λ.
void ChannelsAtLambda(const Phase& phase, double lambda, Vector6d* q, Vector6d* d1, Vector6d* d2) {
  using namespace motion;
  Jet yaw;
  q->setZero();
  d1->setZero();
  d2->setZero();
  if (phase.kind == Step::Kind::kTurn) {
    q->head<2>() = phase.position;
    yaw = {phase.yaw_from + phase.turn_sign * lambda, phase.turn_sign, 0.0};
  } else {
    // While driving, the yaw is the tangent of the smoothed footprint path itself (plus the
    // heading offset), so the body never slips sideways. With ' = d/dλ:
    // ψ = atan2(y', x'), ψ' = N/D, ψ'' = (N_λ·D − N·D_λ)/D², where N = x'y'' − y'x'',
    // D = x'² + y'², N_λ = x'y''' − y'x''' and D_λ = 2(x'x'' + y'y'').
    Eigen::Vector3d g, g1, g2, g3;
    phase.path->Evaluate(lambda, &g, &g1, &g2, &g3);
    const double xp = g1.x(), yp = g1.y(), xpp = g2.x(), ypp = g2.y();
    const double D = xp * xp + yp * yp, N = xp * ypp - yp * xpp;
    const double N_l = xp * g3.y() - yp * g3.x(), D_l = 2.0 * (xp * xpp + yp * ypp);
    q->head<2>() = g.head<2>();
    d1->head<2>() = g1.head<2>();
    d2->head<2>() = g2.head<2>();
    yaw = {PathYaw(phase, g, g1), N / D, (N_l * D - N * D_l) / (D * D)};
  }
  Eigen::Vector3d t, t1, t2;  // footprint height and world gradient of the contact plane
  phase.ground->Evaluate(lambda, &t, &t1, &t2);
  Jet pitch, roll;
  PitchRoll(yaw, {t[1], t1[1], t2[1]}, {t[2], t1[2], t2[2]}, &pitch, &roll);
  const Eigen::Vector2d dp = q->head<2>() - phase.position;  // zero in turns
  (*q)[kZ] = t[0] + t.tail<2>().dot(dp);
  (*d1)[kZ] = t1[0] + t1.tail<2>().dot(dp) + t.tail<2>().dot(d1->head<2>());
  (*d2)[kZ] = t2[0] + t2.tail<2>().dot(dp) + 2.0 * t1.tail<2>().dot(d1->head<2>()) +
              t.tail<2>().dot(d2->head<2>());
  for (const auto& [channel, jet] : {std::make_pair(kYaw, yaw), std::make_pair(kPitch, pitch),
                                     std::make_pair(kRoll, roll)}) {
    (*q)[channel] = jet.v;
    (*d1)[channel] = jet.d1;
    (*d2)[channel] = jet.d2;
  }
}

// Pose channels and their time derivatives at time t inside `phase`; *lambda = its parameter,
// *sample its profile sample (zero at rest).
void ChannelsAt(const Phase& phase, double t, Vector6d* q, Vector6d* dq, Vector6d* ddq, double* lambda,
                motion::ProfileSample* sample) {
  *q = phase.rest_pose;
  dq->setZero();
  ddq->setZero();
  *lambda = 0.0;
  *sample = motion::ProfileSample{};
  if (!phase.profile) return;
  const motion::ProfileSample s = phase.profile->At(t - phase.t0);
  *sample = s;
  *lambda = s.value;
  Vector6d d1, d2;
  ChannelsAtLambda(phase, s.value, q, &d1, &d2);
  *dq = d1 * s.rate;
  *ddq = d2 * (s.rate * s.rate) + d1 * s.accel;
}

// Adds the ride vibration at wheel travel w = wheel0 + c·λ(t): q̇ = q'(w)·ẇ, q̈ = q''(w)·ẇ² + q'(w)·ẅ.
void AddVibration(const RideVibration& vibration, const Phase& phase, const motion::ProfileSample& s,
                  Vector6d* q, Vector6d* dq, Vector6d* ddq) {
  if (!vibration.enabled()) return;
  const double c = phase.wheel_per_lambda;
  Vector6d v, v1, v2;
  vibration.At(phase.wheel0 + c * s.value, &v, &v1, &v2);
  const double w_dot = c * s.rate, w_ddot = c * s.accel;
  *q += v;
  *dq += v1 * w_dot;
  *ddq += v2 * (w_dot * w_dot) + v1 * w_ddot;
}

}  // namespace

BodyState Trajectory::At(int64_t t_ns) const {
  const double t = std::clamp(t_ns * 1e-9, 0.0, impl_->duration);
  const Phase& phase = PhaseAt(impl_->phases, t);
  Vector6d q, dq, ddq;
  double lambda;
  motion::ProfileSample sample;
  ChannelsAt(phase, t, &q, &dq, &ddq, &lambda, &sample);
  AddVibration(impl_->vibration, phase, sample, &q, &dq, &ddq);
  BodyState state = motion::BodyFromChannels(q, dq, ddq, impl_->config.body_height_m);
  state.t_ns = t_ns;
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

namespace regolith::sim {

double Trajectory::WheelTravelAt(int64_t t_ns) const {
  const double t = std::clamp(t_ns * 1e-9, 0.0, impl_->duration);
  const Phase& phase = PhaseAt(impl_->phases, t);
  if (!phase.profile) return phase.wheel0;
  return phase.wheel0 + phase.wheel_per_lambda * phase.profile->At(t - phase.t0).value;
}

}  // namespace regolith::sim
