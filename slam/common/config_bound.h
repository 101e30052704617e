#pragma once
// Value types of the config field description (config_fields.h): the allowed interval of a
// number, the degree <-> radian conversion used at the YAML edge, and the one `Fail` helper of
// the SLAM layer's IsValid functions.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

namespace regolith::slam::config {

/// An allowed interval for a number; open or closed at each end. NaN is never contained.
struct Bound {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  static Bound Any() { return {}; }
  static Bound Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bound NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Bound Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Bound Open(double lo, double hi) { return {lo, hi, true, true}; }
  static Bound OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
  static Bound ClosedOpen(double lo, double hi) { return {lo, hi, false, true}; }
  bool Contains(double v) const {
    if (std::isnan(v)) return false;
    const bool above = lo_open ? v > lo : v >= lo;
    const bool below = hi_open ? v < hi : v <= hi;
    return above && below;
  }
  /// The interval alone: "> 0", "[0, 1]", "(0, 180)", "any" (the docs table's column).
  std::string Interval() const {
    std::ostringstream s;
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi) {
      s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    } else if (has_lo) {
      s << (lo_open ? "> " : ">= ") << lo;
    } else if (has_hi) {
      s << (hi_open ? "< " : "<= ") << hi;
    } else {
      s << "any";
    }
    return s.str();
  }
  /// e.g. "must be > 0", "must be in [0, 1]", "must be in (0, 180)".
  std::string Describe() const {
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi) return "must be in " + Interval();
    if (has_lo || has_hi) return "must be " + Interval();
    return "must be a finite number";
  }
};

/// Degrees at the YAML/report edge, radians inside; the one conversion both directions use.
constexpr double DegToRad(double deg) { return deg * M_PI / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / M_PI; }

/// The shortest decimal that reads back to exactly `v` (std::to_chars): 0.1, 20, 1e-06.
inline std::string ShortestText(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  return std::string(buf, end);
}
/// The same for a float (read back as a double and narrowed: the shortest float text does).
inline std::string ShortestText(float v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  return std::string(buf, end);
}
/// Degrees with the fewest digits that DegToRad converts back to exactly `rad` (30, not
/// 29.999999999999996); the shortest text of RadToDeg(rad) if no decimal does.
inline std::string ShortestDegText(double rad) {
  char buf[64];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, RadToDeg(rad));
    const double deg = std::strtod(buf, nullptr);
    if (DegToRad(deg) == rad) return ShortestText(deg);
  }
  // No decimal of RadToDeg(rad) converts back exactly (0.035 rad): a degree value a few ulps
  // away may, and its shortest text then reads back bit-exact.
  double up = RadToDeg(rad), down = up;
  for (int step = 0; step < 8; ++step) {
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    if (DegToRad(up) == rad) return ShortestText(up);
    if (DegToRad(down) == rad) return ShortestText(down);
  }
  return ShortestText(RadToDeg(rad));
}

/// For IsValid: writes `message` to *why (if given) and returns false.
inline bool Fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}

}  // namespace regolith::slam::config
