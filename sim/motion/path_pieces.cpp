// Piece geometry, lateral offsetting and reversal (used by revisits).
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/motion/path_plan.h"

namespace regolith::sim::motion {
namespace {

constexpr double kGap = 1e-9;  // [m] pieces closer than this are joined

Eigen::Vector2d Dir(double heading) { return {std::cos(heading), std::sin(heading)}; }
Eigen::Vector2d Left(double heading) { return {-std::sin(heading), std::cos(heading)}; }

Piece OffsetOne(const Piece& piece, double lateral_m, const std::string& where) {
  Piece out = piece;
  out.p0 = piece.p0 + lateral_m * Left(piece.heading0);
  if (!piece.IsLine()) {
    // Signed radius r (centre at p0 + r·left); moving left by d leaves the centre, radius r − d.
    const double r = 1.0 / piece.curvature, r_new = r - lateral_m;
    if (r_new * r <= 0.0 || std::abs(r_new) < 1e-6) {
      std::ostringstream msg;
      msg << where << ": lateral_offset_m = " << lateral_m << " reaches the centre of an arc of radius "
          << std::abs(r) << " m";
      throw std::invalid_argument(msg.str());
    }
    out.curvature = 1.0 / r_new;
    out.length = piece.length * r_new / r;
  }
  out.full_length = out.length;
  return out;
}

// Offset lines meeting at a corner no longer touch: move both ends to the offset lines' crossing.
void Reconnect(Piece* a, Piece* b, const std::string& where) {
  const Eigen::Vector2d ua = Dir(a->heading0), ub = Dir(b->heading0);
  const double cross = ua.x() * ub.y() - ua.y() * ub.x();
  const Eigen::Vector2d b_end = b->EndPoint();
  const Eigen::Vector2d w = b->p0 - a->p0;
  const double t = (w.x() * ub.y() - w.y() * ub.x()) / cross;
  const Eigen::Vector2d x = a->p0 + t * ua;
  const double b_length = (b_end - x).dot(ub);
  if (t <= 0.0 || b_length <= 0.0) {
    throw std::invalid_argument(where + ": lateral_offset_m is too large for a corner of the revisited path");
  }
  a->length = a->full_length = t;
  b->p0 = x;
  b->length = b->full_length = b_length;
}

}  // namespace

Eigen::Vector2d Piece::PointAt(double s) const {
  if (IsLine()) return p0 + s * Dir(heading0);
  const double h1 = heading0 + curvature * s;
  return p0 + Eigen::Vector2d(std::sin(h1) - std::sin(heading0), std::cos(heading0) - std::cos(h1)) /
                  curvature;
}

std::string SegmentName(const PathConfig& config, int index) {
  static const char* kNames[] = {"line", "arc", "circle", "figure_eight", "turn_in_place",
                                 "stop", "revisit", "waypoints"};
  std::ostringstream out;
  out << "path.segments[" << index << "]";
  if (index >= 0 && index < static_cast<int>(config.segments.size()))
    out << " (" << kNames[static_cast<int>(config.segments[index].kind)] << ")";
  return out.str();
}

std::vector<Piece> OffsetPieces(const std::vector<Piece>& pieces, double lateral_m, bool reverse,
                                const std::string& where) {
  std::vector<Piece> out;
  for (const Piece& piece : pieces) {
    Piece next = OffsetOne(piece, lateral_m, where);
    if (!out.empty() && (out.back().EndPoint() - next.p0).norm() > kGap) {
      if (out.back().IsLine() && next.IsLine() &&
          std::abs(std::sin(next.heading0 - out.back().heading0)) > 1e-9) {
        Reconnect(&out.back(), &next, where);
      } else {
        Piece bridge;  // a non-tangent arc junction: join the offset ends with a short line
        bridge.p0 = out.back().EndPoint();
        const Eigen::Vector2d gap = next.p0 - bridge.p0;
        bridge.heading0 = std::atan2(gap.y(), gap.x());
        bridge.length = bridge.full_length = gap.norm();
        bridge.segment = next.segment;
        out.push_back(bridge);
      }
    }
    out.push_back(next);
  }
  if (!reverse) return out;
  std::vector<Piece> reversed;
  for (int k = static_cast<int>(out.size()) - 1; k >= 0; --k) {
    Piece r = out[k];
    r.p0 = out[k].EndPoint();
    r.heading0 = out[k].EndHeading() + M_PI;
    r.curvature = -out[k].curvature;
    r.blend_start = k + 1 < static_cast<int>(out.size()) ? out[k + 1].blend_start : false;
    reversed.push_back(r);
  }
  return reversed;
}

std::vector<Piece> RotatePieces(const std::vector<Piece>& pieces, double angle_rad) {
  if (angle_rad == 0.0 || pieces.empty()) return pieces;
  double total = 0.0;
  for (const Piece& piece : pieces) total += piece.length;
  Eigen::Vector2d pivot = pieces.back().EndPoint();
  double before = 0.0;
  for (const Piece& piece : pieces) {
    if (before + piece.length >= 0.5 * total) {
      pivot = piece.PointAt(0.5 * total - before);
      break;
    }
    before += piece.length;
  }
  const Eigen::Rotation2Dd R(angle_rad);
  std::vector<Piece> out = pieces;
  for (Piece& piece : out) {
    piece.p0 = pivot + R * (piece.p0 - pivot);
    piece.heading0 += angle_rad;
  }
  return out;
}

}  // namespace regolith::sim::motion
