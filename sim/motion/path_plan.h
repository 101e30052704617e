#pragma once
// The rover's plan in the ground plane: path segments expanded into G1 pieces (lines, arcs),
// line-line corners filleted, and the rest split into drives, turns in place and stops.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/motion/trajectory.h"

namespace regolith::sim::motion {

/// A line (curvature 0) or circular arc in the ground plane, parametrized by arc length.
struct Piece {
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero();  ///< start point [m]
  double heading0 = 0.0;    ///< tangent direction at the start, ccw from x [rad], unwrapped
  double length = 0.0;      ///< [m]
  double curvature = 0.0;   ///< signed, + = turning left [1/m]
  double full_length = 0.0; ///< length before corner trimming [m]
  double heading_offset = 0.0;  ///< body yaw minus path tangent [rad]
  bool blend_start = false;     ///< a corner with a preceding line may be filleted
  int segment = 0;              ///< index of the path segment it comes from

  bool IsLine() const { return curvature == 0.0; }
  Eigen::Vector2d PointAt(double s) const;
  double HeadingAt(double s) const { return heading0 + curvature * s; }
  Eigen::Vector2d EndPoint() const { return PointAt(length); }
  double EndHeading() const { return HeadingAt(length); }
};

/// One step of the plan.
struct Step {
  enum class Kind { kDrive, kTurn, kStop };
  Kind kind = Kind::kStop;
  int segment = 0;                 ///< path segment that caused it
  std::vector<Piece> pieces;       ///< kDrive: a G1 chain with continuous heading
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< kTurn / kStop: footprint centre [m]
  double yaw_from = 0.0;           ///< kTurn: body yaw before; kStop: body yaw [rad]
  double yaw_to = 0.0;             ///< kTurn: body yaw after [rad]
  double duration_s = 0.0;         ///< kStop: standing time [s]
};

/// "path.segments[3] (revisit)", the prefix of every error about a segment.
std::string SegmentName(const PathConfig& config, int index);

/// Expands and assembles the plan; throws std::invalid_argument naming segment and field.
std::vector<Step> PlanPath(const PathConfig& config);

/// Pieces offset `lateral_m` to the left of their direction (line-line corners re-intersected),
/// then optionally reversed. Throws if an arc's radius would become ≤ 0.
std::vector<Piece> OffsetPieces(const std::vector<Piece>& pieces, double lateral_m, bool reverse,
                                const std::string& where);
/// `pieces` turned by `angle_rad` about the point at half their total length (a revisit that
/// crosses its original there at that angle).
std::vector<Piece> RotatePieces(const std::vector<Piece>& pieces, double angle_rad);

}  // namespace regolith::sim::motion
