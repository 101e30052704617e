// Segments -> G1 pieces (Expander) -> drives, turns in place and stops (Assembler).
#include "sim/motion/path_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith::sim::motion {
namespace {

constexpr double kSamePoint = 1e-6;    // [m]
constexpr double kSameAngle = 1e-9;    // [rad]
constexpr double kOnCircle = 1e-3;     // start of a circle this close to it counts as on it [m]
constexpr double kOnCircleRelative = 1e-4;  // ... or this fraction of the radius, if larger [-]
constexpr double kMaxBlendAngle = 170.0 * M_PI / 180.0;  // sharper corners are turned in place
constexpr double kMinBlendRatio = 0.2;  // fillets tighter than this × corner radius: turn instead

double Wrap(double angle) { return std::remainder(angle, 2.0 * M_PI); }
Eigen::Vector2d Dir(double heading) { return {std::cos(heading), std::sin(heading)}; }

std::string Point(const Eigen::Vector2d& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

// Builds steps from a stream of pieces, turns and stops; blends line-line corners.
class Assembler {
 public:
  explicit Assembler(const PathConfig& config)
      : position_(config.start), yaw_(config.start_heading_rad),
        corner_radius_(config.corner_radius_m > 0.0 ? config.corner_radius_m
                                                    : config.speed_mps / config.max_yaw_rate_rps) {}

  void Add(Piece piece) {
    if (piece.length < kSameAngle) return;
    if (!chain_.empty()) {
      const Piece& last = chain_.back();
      const double delta = Wrap(piece.heading0 - last.EndHeading());
      const bool same_offset = std::abs(piece.heading_offset - last.heading_offset) < kSameAngle;
      if (same_offset && std::abs(delta) < kSameAngle) {
        piece.heading0 = last.EndHeading() + delta;
        chain_.push_back(piece);
        return;
      }
      if (same_offset && last.IsLine() && piece.IsLine() && piece.blend_start &&
          Fillet(piece, delta)) {
        return;
      }
      Flush();
    }
    const double desired = piece.heading0 + piece.heading_offset;
    TurnTo(yaw_ + Wrap(desired - yaw_), piece.segment);
    piece.heading0 = yaw_ - piece.heading_offset;
    chain_.push_back(piece);
  }
  void Turn(double angle, int segment) {
    Flush();
    TurnTo(yaw_ + angle, segment);
  }
  void Stop(double duration_s, int segment) {
    Flush();
    Step step;
    step.kind = Step::Kind::kStop;
    step.segment = segment;
    step.position = position_;
    step.yaw_from = step.yaw_to = yaw_;
    step.duration_s = duration_s;
    steps_.push_back(step);
  }
  std::vector<Step> Finish() {
    Flush();
    return std::move(steps_);
  }

 private:
  // Replaces the corner between the chain's last line and `line` by a tangent arc.
  bool Fillet(Piece line, double delta) {
    if (std::abs(delta) > kMaxBlendAngle) return false;
    Piece& last = chain_.back();
    const double half_tan = std::tan(0.5 * std::abs(delta));
    const double radius =
        std::min(corner_radius_, 0.5 * std::min(last.full_length, line.full_length) / half_tan);
    if (radius < kMinBlendRatio * corner_radius_) return false;
    const double trim = radius * half_tan;
    const Eigen::Vector2d corner = last.EndPoint();
    last.length -= trim;
    Piece arc = last;
    arc.p0 = last.EndPoint();
    arc.heading0 = last.EndHeading();
    arc.curvature = (delta > 0.0 ? 1.0 : -1.0) / radius;
    arc.length = arc.full_length = radius * std::abs(delta);
    arc.segment = line.segment;
    arc.blend_start = false;
    if (last.length < kSameAngle) chain_.pop_back();
    line.heading0 = arc.EndHeading();
    line.p0 = corner + trim * Dir(line.heading0);
    line.length -= trim;
    chain_.push_back(arc);
    if (line.length >= kSameAngle) chain_.push_back(line);
    return true;
  }
  void TurnTo(double yaw, int segment) {
    if (std::abs(yaw - yaw_) < kSameAngle) return;
    Step step;
    step.kind = Step::Kind::kTurn;
    step.segment = segment;
    step.position = position_;
    step.yaw_from = yaw_;
    step.yaw_to = yaw;
    steps_.push_back(step);
    yaw_ = yaw;
  }
  void Flush() {
    if (chain_.empty()) return;
    Step step;
    step.kind = Step::Kind::kDrive;
    step.segment = chain_.front().segment;
    step.pieces = std::move(chain_);
    chain_.clear();
    position_ = step.pieces.back().EndPoint();
    yaw_ = step.pieces.back().EndHeading() + step.pieces.back().heading_offset;
    steps_.push_back(std::move(step));
  }

  Eigen::Vector2d position_;
  double yaw_;
  double corner_radius_;
  std::vector<Piece> chain_;
  std::vector<Step> steps_;
};

// Walks the segments, keeping the path position and tangent heading.
class Expander {
 public:
  explicit Expander(const PathConfig& config)
      : config_(config), assembler_(config), position_(config.start),
        heading_(config.start_heading_rad), raw_(config.segments.size()) {}

  std::vector<Step> Run() {
    for (int i = 0; i < static_cast<int>(config_.segments.size()); ++i) Expand(i);
    return assembler_.Finish();
  }

 private:
  void Expand(int i) {
    const PathSegment& seg = config_.segments[i];
    const std::string where = SegmentName(config_, i);
    using Kind = PathSegment::Kind;
    switch (seg.kind) {
      case Kind::kLine: Line(seg.to, i, true, where + ": to = " + Point(seg.to)); break;
      case Kind::kWaypoints:
        for (size_t j = 0; j < seg.waypoints.size(); ++j) {
          Line(seg.waypoints[j], i, true,
               where + ": waypoints[" + std::to_string(j) + "] = " + Point(seg.waypoints[j]));
        }
        break;
      case Kind::kArc:
        Arc(heading_, (seg.angle_rad > 0 ? 1.0 : -1.0) / seg.radius_m,
            seg.radius_m * std::abs(seg.angle_rad), i);
        break;
      case Kind::kCircle: Circle(seg, i, where); break;
      case Kind::kFigureEight: {
        if ((seg.center - position_).norm() > kSamePoint) Line(seg.center, i, false, "");
        const double left = seg.clockwise ? -1.0 : 1.0;
        Arc(heading_, left / seg.radius_m, 2.0 * M_PI * seg.radius_m, i);
        Arc(heading_, -left / seg.radius_m, 2.0 * M_PI * seg.radius_m, i);
        break;
      }
      case Kind::kTurnInPlace:
        heading_ += seg.angle_rad;
        assembler_.Turn(seg.angle_rad, i);
        break;
      case Kind::kStop: assembler_.Stop(seg.duration_s, i); break;
      case Kind::kRevisit: Revisit(seg, i, where); break;
    }
  }

  // A line to `to`; `record` = part of the segment's own geometry (revisited later).
  void Line(const Eigen::Vector2d& to, int i, bool record, const std::string& what) {
    const Eigen::Vector2d d = to - position_;
    if (d.norm() < kSamePoint) throw std::invalid_argument(what + " is the current position");
    Piece piece;
    piece.p0 = position_;
    piece.heading0 = heading_ + Wrap(std::atan2(d.y(), d.x()) - heading_);
    piece.length = piece.full_length = d.norm();
    piece.blend_start = true;
    Push(piece, i, record);
  }
  void Arc(double heading0, double curvature, double length, int i) {
    Piece piece;
    piece.p0 = position_;
    piece.heading0 = heading0;
    piece.curvature = curvature;
    piece.length = piece.full_length = length;
    Push(piece, i, true);
  }
  void Push(Piece piece, int i, bool record) {
    piece.segment = i;
    if (record) raw_[i].push_back(piece);
    assembler_.Add(piece);
    position_ = piece.EndPoint();
    heading_ = piece.EndHeading();
  }

  void Circle(const PathSegment& seg, int i, const std::string& where) {
    const Eigen::Vector2d to_center = seg.center - position_;
    const double d = to_center.norm(), r = seg.radius_m, left = seg.clockwise ? -1.0 : 1.0;
    // "On the circle" within 1 mm (or 1e-4 r): start points typed in a YAML file or reached by a
    // spline-fitted earlier segment are not exact to a micrometre.
    const double on_circle = std::max(kOnCircle, kOnCircleRelative * r);
    if (d < r - on_circle) {
      std::ostringstream msg;
      msg << where << ": the rover at " << Point(position_) << " is inside the circle (distance " << d
          << " m < radius_m " << r << ")";
      throw std::invalid_argument(msg.str());
    }
    double heading;
    if (d <= r + on_circle) {  // on the circle: tangent, centre on the turning side
      heading = std::atan2(to_center.y(), to_center.x()) - left * 0.5 * M_PI;
    } else {                    // tangent approach line from outside
      heading = std::atan2(to_center.y(), to_center.x()) - left * std::asin(r / d);
      Line(position_ + std::sqrt(d * d - r * r) * Dir(heading), i, false, "");
    }
    Arc(heading_ + Wrap(heading - heading_), left / r, 2.0 * M_PI * r, i);
  }

  void Revisit(const PathSegment& seg, int i, const std::string& where) {
    const std::vector<Piece>& source = raw_[seg.revisit_segment];
    if (source.empty()) {
      throw std::invalid_argument(where + ": revisit_segment = " + std::to_string(seg.revisit_segment) +
                                  " has no path to revisit");
    }
    std::vector<Piece> pieces =
        RotatePieces(OffsetPieces(source, seg.lateral_offset_m, seg.reverse, where), seg.cross_angle_rad);
    if ((pieces.front().p0 - position_).norm() > kSamePoint) Line(pieces.front().p0, i, false, "");
    pieces.front().blend_start = false;  // keep the revisited geometry exact
    for (Piece& piece : pieces) {
      piece.heading_offset = seg.heading_offset_rad;
      Push(piece, i, true);
    }
  }

  const PathConfig& config_;
  Assembler assembler_;
  Eigen::Vector2d position_;
  double heading_;
  std::vector<std::vector<Piece>> raw_;
};

}  // namespace

std::vector<Step> PlanPath(const PathConfig& config) { return Expander(config).Run(); }

}  // namespace regolith::sim::motion
