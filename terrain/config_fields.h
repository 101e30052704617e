#pragma once
// One description per config field for the simulator layers (terrain/ and sim/), the twin of
// slam/common/config_fields.h: the dependency rule (DESIGN.md §2) keeps slam/ and terrain/ apart,
// so each layer has its own copy of this small vocabulary, with the same visitor interface.
// Every config struct of terrain/ and sim/ that a scenario file sets lists its fields once, in
// a member template `VisitFields`, with name, unit, bounds and a one-line doc:
//
//   struct CraterConfig {
//     double sfd_b = 2.0;  ///< size-frequency slope [-]
//     template <class V> void VisitFields(V& v) {
//       v.Num("sfd_b", sfd_b, "-", config::Bound::Positive(), "size-frequency slope");
//     }
//     bool IsValid(std::string* why) const;  // = config::Validate(*this, why) && cross-field checks
//   };
//
// Visitor interface (every visitor implements all of these; the scenario layer's YAML reader,
// writer and docs table in scenarios/config_yaml.h and scenarios/config_docs.h serve both
// layers):
//   Num(name, T& value, unit, Bound, doc)       T = double, float, int, uint64_t
//   Angle(name, double& rad, Bound_deg, doc)    stored in radians, read/written/documented in degrees
//   Flag(name, bool& value, doc)
//   Enum(name, E& value, {{"text", E::kValue}, ...}, doc)
//   Vec(name, Eigen::Vector2d|3d& value, unit, doc)   every component finite
//   Sub(name, Nested& nested)                   a nested config with its own VisitFields
#include <Eigen/Core>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace regolith::terrain::config {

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
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// "must be > 0", "must be in [0, 1]"; the same words as slam::config::Bound::Describe.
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

constexpr double DegToRad(double deg) { return deg * M_PI / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / M_PI; }

/// Names of an enum's values, in the order they are documented.
template <class E>
using EnumNames = std::vector<std::pair<const char*, E>>;

/// Walks a const config with a visitor that does not modify fields (validation, writing, docs).
template <class Config, class V>
void Visit(const Config& config, V& visitor) {
  const_cast<Config&>(config).VisitFields(visitor);
}

/// The validating visitor behind `Validate`: the first field out of bounds names itself as
/// "prefix.name: value must be ...". A Sub runs the nested struct's own IsValid.
class Validator {
 public:
  template <class T>
  void Num(const char* name, T& value, const char* /*unit*/, const Bound& bound, const char* /*doc*/) {
    static_assert(std::is_arithmetic_v<T>, "Num takes arithmetic fields");
    const double v = static_cast<double>(value);
    if (ok_ && (!std::isfinite(v) || !bound.Contains(v))) Fail(name, Text(v) + " " + bound.Describe());
  }
  void Angle(const char* name, double& rad, const Bound& bound_deg, const char* doc) {
    double deg = RadToDeg(rad);
    Num(name, deg, "deg", bound_deg, doc);
  }
  void Flag(const char* /*name*/, bool& /*value*/, const char* /*doc*/) {}
  template <class E>
  void Enum(const char* name, E& value, const EnumNames<E>& names, const char* /*doc*/) {
    for (const auto& entry : names) {
      if (entry.second == value) return;
    }
    if (ok_) Fail(name, std::to_string(static_cast<long long>(value)) + " is not a known value");
  }
  template <class Derived>
  void Vec(const char* name, Eigen::MatrixBase<Derived>& value, const char* /*unit*/, const char* /*doc*/) {
    if (ok_ && !value.allFinite()) Fail(name, "every component must be finite");
  }
  template <class Nested>
  void Sub(const char* name, Nested& nested) {
    std::string why;
    if (ok_ && !nested.IsValid(&why)) {
      ok_ = false;
      why_ = std::string(name) + "." + why;
    }
  }
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }

 private:
  static std::string Text(double v) {
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
  }
  void Fail(const char* name, const std::string& what) {
    ok_ = false;
    why_ = std::string(name) + ": " + what;
  }
  bool ok_ = true;
  std::string why_;
};

/// Checks every field of `config` against its bounds (and every Sub with its own IsValid);
/// on failure writes "path.field: reason" (the path relative to `config`).
template <class Config>
bool Validate(const Config& config, std::string* why) {
  Validator v;
  Visit(config, v);
  if (!v.ok() && why) *why = v.why();
  return v.ok();
}

}  // namespace regolith::terrain::config
