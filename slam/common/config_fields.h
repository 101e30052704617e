#pragma once
// One description per config field (DESIGN.md §3, scenarios/README.md "SLAM config"): every
// config struct lists its fields once, in a member template `VisitFields`, with name, unit,
// bounds, and a one-line doc. The YAML reader and writer (scenarios/config_yaml.h), validation
// (IsValid) and the docs table (`regolith config --docs`) are all generated from that one
// list, so they cannot disagree.
//
//   struct SubmapBuilderConfig {
//     double max_path_m = 7.0;                               ///< close a submap beyond this [m]
//     double keyframe_rotation_rad = config::DegToRad(10);  ///< new keyframe beyond this [rad]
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
//   Enum(name, E& value, {{"text", E::kValue}, ...}, doc)   an enum spelled by its names
//   Sub(name, Nested& nested)                 a nested config with its own VisitFields
// `VisitFields` is non-const; visitors that only read (validation, writing) call it through
// `config::Visit(const Config&, V&)`, a const_cast, and never modify the fields.
// Validation of a Sub calls the nested struct's own IsValid (so its cross-field checks run)
// and prefixes the message with the Sub's name: "submap.keyframe.grid_cols: 0 must be in [1, 64]".
// Defaults of angles are written in degrees (`config::DegToRad(2.0)`), so that config.yaml
// prints the user's "2", not 2.0053522829578814.
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "slam/common/config_bound.h"

namespace regolith::slam::config {

/// Names of an enum's values, in the order they are documented.
template <class E>
using EnumNames = std::vector<std::pair<const char*, E>>;

/// Walks a const config with a visitor that does not modify fields (validation, writing, docs).
template <class Config, class V>
void Visit(const Config& config, V& visitor) {
  const_cast<Config&>(config).VisitFields(visitor);
}

/// True when T has `bool IsValid(std::string*) const`.
template <class T, class = void>
struct HasIsValid : std::false_type {};
template <class T>
struct HasIsValid<T, std::void_t<decltype(std::declval<const T&>().IsValid(std::declval<std::string*>()))>>
    : std::true_type {};

/// "a, b, c" of a list of names.
template <class List, class Name>
std::string JoinNames(const List& list, Name name_of) {
  std::string out;
  for (const auto& item : list) out += (out.empty() ? "" : ", ") + std::string(name_of(item));
  return out;
}

/// The validating visitor behind `Validate`: the first field out of bounds names itself as
/// "prefix.name: value must be ...".
class Validator {
 public:
  explicit Validator(std::string prefix = "") : prefix_(std::move(prefix)) {}
  template <class T>
  void Num(const char* name, T& value, const char* /*unit*/, const Bound& bound, const char* /*doc*/) {
    static_assert(std::is_arithmetic_v<T>, "Num takes arithmetic fields");
    const double v = static_cast<double>(value);
    if (ok_ && (!std::isfinite(v) || !bound.Contains(v))) Fail(name, Str(v) + " " + bound.Describe());
  }
  void Angle(const char* name, double& rad, const Bound& bound_deg, const char* doc) {
    double deg = RadToDeg(rad);
    Num(name, deg, "deg", bound_deg, doc);
  }
  void Flag(const char* /*name*/, bool& /*value*/, const char* /*doc*/) {}
  void Choice(const char* name, std::string& value, const std::vector<std::string>& allowed, const char* /*doc*/) {
    for (const auto& a : allowed) {
      if (a == value) return;
    }
    if (ok_) Fail(name, "'" + value + "' must be one of " + JoinNames(allowed, [](const std::string& a) { return a; }));
  }
  template <class E>
  void Enum(const char* name, E& value, const EnumNames<E>& names, const char* /*doc*/) {
    for (const auto& [text, e] : names) {
      if (e == value) return;
    }
    if (ok_) Fail(name, std::to_string(static_cast<long long>(value)) + " is not a known value");
  }
  template <class Nested>
  void Sub(const char* name, Nested& nested) {
    if (!ok_) return;
    if constexpr (HasIsValid<Nested>::value) {
      std::string why;
      if (!nested.IsValid(&why)) Fail(name, why, '.');
    } else {
      Validator inner;
      nested.VisitFields(inner);
      if (!inner.ok_) Fail(name, inner.why_, '.');
    }
  }
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }

 private:
  static std::string Str(double v) { return ShortestText(v); }
  void Fail(const char* name, const std::string& what, char separator = ':') {
    ok_ = false;
    const std::string path = prefix_.empty() ? name : prefix_ + "." + name;
    why_ = separator == '.' ? path + "." + what : path + ": " + what;
  }
  std::string prefix_;
  bool ok_ = true;
  std::string why_;
};

/// Checks every field of `config` against its bounds (and every Sub with its own IsValid);
/// on failure writes "path.field: reason".
template <class Config>
bool Validate(const Config& config, std::string* why) {
  Validator v;
  Visit(config, v);
  if (!v.ok() && why) *why = v.why();
  return v.ok();
}

}  // namespace regolith::slam::config
