#pragma once
// One description per config field (DESIGN.md §3, scenarios/README.md "SLAM config"): every
// config struct lists its fields once, in a member template `VisitFields`, with name, unit,
// bounds, and a one-line doc. The YAML reader and writer (scenarios/), validation (IsValid)
// and the docs table are all generated from that one list, so they cannot disagree.
//
//   struct SubmapBuilderConfig {
//     double max_path_m = 7.0;               ///< close a submap beyond this path length [m]
//     double keyframe_rotation_rad = 0.1745; ///< new keyframe beyond this rotation [rad]
//     KeyframeConfig keyframe;
//     template <class V> void VisitFields(V& v) {
//       v.Num("max_path_m", max_path_m, "m", config::Bound::Positive(), "close a submap beyond this path length");
//       v.Angle("keyframe_rotation_deg", keyframe_rotation_rad, config::Bound::Open(0, 180), "new keyframe beyond this rotation");
//       v.Sub("keyframe", keyframe);
//     }
//     bool IsValid(std::string* why) const;  // = config::Validate(*this, why) && cross-field checks
//   };
//
// Visitor interface (every visitor implements all of these):
//   Num(name, T& value, unit, Bound, doc)     T = double, float, int, int64_t, uint64_t
//   Angle(name, double& rad, Bound_deg, doc)  stored in radians, read/written/documented in degrees
//   Flag(name, bool& value, doc)
//   Choice(name, std::string& value, std::vector<std::string> allowed, doc)
//   Sub(name, Nested& nested)                 a nested config with its own VisitFields
// `VisitFields` is non-const; visitors that only read (validation, writing) call it through
// a const_cast and never modify the fields.
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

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
  /// e.g. "must be > 0", "must be in [0, 1]", "must be in (0, 180)".
  std::string Describe() const {
    std::ostringstream s;
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi) {
      s << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    } else if (has_lo) {
      s << "must be " << (lo_open ? "> " : ">= ") << lo;
    } else if (has_hi) {
      s << "must be " << (hi_open ? "< " : "<= ") << hi;
    } else {
      s << "must be a finite number";
    }
    return s.str();
  }
};

/// The validating visitor behind `Validate`: the first field out of bounds names itself as
/// "prefix.name: value must be ...".
class Validator {
 public:
  explicit Validator(std::string prefix = "") : prefix_(std::move(prefix)) {}
  template <class T>
  void Num(const char* name, T& value, const char* /*unit*/, const Bound& bound, const char* /*doc*/) {
    static_assert(std::is_arithmetic_v<T>, "Num takes arithmetic fields");
    if (!ok_) return;
    const double v = static_cast<double>(value);
    if (!bound.Contains(v) || (!std::isfinite(v) && (std::isfinite(bound.lo) || std::isfinite(bound.hi)))) {
      Fail(name, Str(v) + " " + bound.Describe());
    }
  }
  void Angle(const char* name, double& rad, const Bound& bound_deg, const char* doc) {
    double deg = rad * 180.0 / M_PI;
    Num(name, deg, "deg", bound_deg, doc);
  }
  void Flag(const char* /*name*/, bool& /*value*/, const char* /*doc*/) {}
  void Choice(const char* name, std::string& value, const std::vector<std::string>& allowed, const char* /*doc*/) {
    if (!ok_) return;
    for (const auto& a : allowed) {
      if (a == value) return;
    }
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    Fail(name, "'" + value + "' must be one of " + list);
  }
  template <class Nested>
  void Sub(const char* name, Nested& nested) {
    if (!ok_) return;
    Validator inner(Path(name));
    nested.VisitFields(inner);
    if (!inner.ok_) {
      ok_ = false;
      why_ = inner.why_;
    }
  }
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }

 private:
  std::string Path(const char* name) const { return prefix_.empty() ? name : prefix_ + "." + name; }
  static std::string Str(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  }
  void Fail(const char* name, const std::string& what) {
    ok_ = false;
    why_ = Path(name) + ": " + what;
  }
  std::string prefix_;
  bool ok_ = true;
  std::string why_;
};

/// Checks every field of `config` against its bounds; on failure writes "path.field: reason".
template <class Config>
bool Validate(const Config& config, std::string* why) {
  Validator v;
  const_cast<Config&>(config).VisitFields(v);
  if (!v.ok() && why) *why = v.why();
  return v.ok();
}

}  // namespace regolith::slam::config
