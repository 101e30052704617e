#pragma once
// YAML reading and writing of any config that describes its fields once in `VisitFields`
// (slam/common/config_fields.h for the SLAM core, terrain/config_fields.h for the simulator:
// the same visitor interface, each layer with its own Bound type). Reading goes through MapReader, so that unknown keys, wrong
// types and out-of-range values fail as "file:line: slam.submap.max_path_m: -1 must be > 0";
// writing gives every value in effect, numbers in their shortest exact form and angles in
// degrees, in the same key layout the reader accepts.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scenarios/yaml_reader.h"
#include "slam/common/config_fields.h"

namespace regolith::scenarios {

/// Applies the keys present in one map to the fields (absent keys keep their values).
class YamlFieldReader {
 public:
  explicit YamlFieldReader(MapReader* reader) : r_(reader) {}
  template <class T, class AnyBound>
  void Num(const char* name, T& value, const char*, const AnyBound& bound, const char*) {
    r_->Get(name, &value, ToBound(bound));
  }
  template <class AnyBound>
  void Angle(const char* name, double& rad, const AnyBound& bound_deg, const char*) {
    r_->GetDeg(name, &rad, ToBound(bound_deg));
  }
  void Flag(const char* name, bool& value, const char*) { r_->Get(name, &value); }
  template <int N>
  void Vec(const char* name, Eigen::Matrix<double, N, 1>& value, const char*, const char*) {
    r_->Get(name, &value);
  }
  void Choice(const char* name, std::string& value, const std::vector<std::string>& allowed, const char*) {
    std::string text = value;
    r_->Get(name, &text);
    for (const auto& a : allowed) {
      if (a == text) {
        value = text;
        return;
      }
    }
    r_->Fail(name, "'" + text + "' is not one of " + slam::config::JoinNames(allowed, [](const std::string& a) { return a; }));
  }
  template <class E>
  void Enum(const char* name, E& value, const slam::config::EnumNames<E>& names, const char*) {
    if (!r_->Has(name)) {
      r_->Raw(name);  // known key, default kept
      return;
    }
    std::string text;
    r_->Get(name, &text);
    for (const auto& [n, e] : names) {
      if (text == n) {
        value = e;
        return;
      }
    }
    r_->Fail(name, "'" + text + "' is not one of " + slam::config::JoinNames(names, [](const auto& p) { return p.first; }));
  }
  /// Reads the nested map, rejects its unknown keys and runs its IsValid (cross-field checks)
  /// so that those errors name the nested key's line too.
  template <class Nested>
  void Sub(const char* name, Nested& nested) {
    MapReader child = r_->Child(name);
    ReadFields(&child, nested);
  }
  template <class Config>
  static void ReadFields(MapReader* reader, Config& config) {
    YamlFieldReader visitor(reader);
    config.VisitFields(visitor);
    reader->Finish();
    if constexpr (slam::config::HasIsValid<Config>::value) {
      std::string why;
      if (!config.IsValid(&why)) {
        const size_t colon = why.find(": ");
        if (colon == std::string::npos) reader->FailHere(why);
        reader->FailPath(why.substr(0, colon), why.substr(colon + 2));
      }
    }
  }

 private:
  MapReader* r_;
};

/// Every field into a YAML map, in VisitFields order.
class YamlFieldWriter {
 public:
  explicit YamlFieldWriter(YAML::Node* node) : n_(node) {}
  template <class T, class AnyBound>
  void Num(const char* name, T& value, const char*, const AnyBound&, const char*) {
    if constexpr (std::is_floating_point_v<T>) {
      (*n_)[name] = slam::config::ShortestText(value);
    } else {
      (*n_)[name] = value;
    }
  }
  template <class AnyBound>
  void Angle(const char* name, double& rad, const AnyBound&, const char*) {
    (*n_)[name] = slam::config::ShortestDegText(rad);
  }
  void Flag(const char* name, bool& value, const char*) { (*n_)[name] = value; }
  template <int N>
  void Vec(const char* name, Eigen::Matrix<double, N, 1>& value, const char*, const char*) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (int i = 0; i < N; ++i) seq.push_back(slam::config::ShortestText(value[i]));
    seq.SetStyle(YAML::EmitterStyle::Flow);
    (*n_)[name] = seq;
  }
  void Choice(const char* name, std::string& value, const std::vector<std::string>&, const char*) { (*n_)[name] = value; }
  template <class E>
  void Enum(const char* name, E& value, const slam::config::EnumNames<E>& names, const char*) {
    for (const auto& [text, e] : names) {
      if (e == value) (*n_)[name] = text;
    }
  }
  template <class Nested>
  void Sub(const char* name, Nested& nested) {
    YAML::Node child(YAML::NodeType::Map);
    YamlFieldWriter inner(&child);
    nested.VisitFields(inner);
    (*n_)[name] = child;
  }

 private:
  YAML::Node* n_;
};

/// A config as a YAML map with every value in effect.
template <class Config>
YAML::Node FieldsToYaml(const Config& config) {
  YAML::Node node(YAML::NodeType::Map);
  YamlFieldWriter writer(&node);
  slam::config::Visit(config, writer);
  return node;
}

}  // namespace regolith::scenarios
