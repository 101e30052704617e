// PathConfig::IsValid: every field and segment checked; messages name the segment and field.
#include <cmath>
#include <sstream>

#include "sim/motion/path_plan.h"
#include "sim/motion/trajectory.h"
#include "terrain/validation.h"

namespace regolith::sim {
namespace {

using terrain::Fail;

template <typename T>
std::string Field(const std::string& where, const char* field, const T& value, const char* rule) {
  std::ostringstream out;
  out << where << ": " << field << " = " << value << " " << rule;
  return out.str();
}

bool IsDrive(PathSegment::Kind kind) {
  return kind != PathSegment::Kind::kTurnInPlace && kind != PathSegment::Kind::kStop;
}

bool SegmentIsValid(const PathConfig& config, int i, std::string* why) {
  const PathSegment& seg = config.segments[i];
  const std::string where = motion::SegmentName(config, i).substr(std::string("path.").size());  // relative
  using Kind = PathSegment::Kind;
  const bool round = seg.kind == Kind::kArc || seg.kind == Kind::kCircle || seg.kind == Kind::kFigureEight;
  if (round && !(seg.radius_m > 0.0 && std::isfinite(seg.radius_m)))
    return Fail(why, Field(where, "radius_m", seg.radius_m, "must be > 0"));
  if ((seg.kind == Kind::kArc || seg.kind == Kind::kTurnInPlace) &&
      !(seg.angle_rad != 0.0 && std::isfinite(seg.angle_rad)))
    return Fail(why, Field(where, "angle_rad", seg.angle_rad, "must be finite and non-zero"));
  if (seg.kind == Kind::kStop && !(seg.duration_s > 0.0 && std::isfinite(seg.duration_s)))
    return Fail(why, Field(where, "duration_s", seg.duration_s, "must be > 0"));
  if (seg.kind == Kind::kWaypoints && seg.waypoints.empty())
    return Fail(why, where + ": waypoints is empty");
  if (seg.kind == Kind::kRevisit) {
    if (seg.revisit_segment < 0 || seg.revisit_segment >= i)
      return Fail(why, Field(where, "revisit_segment", seg.revisit_segment,
                             ("is not an earlier segment (0.." + std::to_string(i - 1) + ")").c_str()));
    if (!IsDrive(config.segments[seg.revisit_segment].kind))
      return Fail(why, Field(where, "revisit_segment", seg.revisit_segment,
                             "is a turn or stop, not a drive"));
    if (!std::isfinite(seg.lateral_offset_m))
      return Fail(why, Field(where, "lateral_offset_m", seg.lateral_offset_m, "must be finite"));
    if (!std::isfinite(seg.heading_offset_rad))
      return Fail(why, Field(where, "heading_offset_rad", seg.heading_offset_rad, "must be finite"));
    if (!std::isfinite(seg.cross_angle_rad))
      return Fail(why, Field(where, "cross_angle_rad", seg.cross_angle_rad, "must be finite"));
  }
  return true;
}

}  // namespace

bool PathConfig::IsValid(std::string* why) const {
  if (!terrain::config::Validate(*this, why)) return false;
  if (segments.empty()) return Fail(why, "segments: the list is empty");
  for (int i = 0; i < static_cast<int>(segments.size()); ++i)
    if (!SegmentIsValid(*this, i, why)) return false;
  return true;
}

}  // namespace regolith::sim
