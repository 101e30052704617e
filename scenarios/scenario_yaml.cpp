// Scenario loading: file -> YAML (quick overrides merged, sweep value substituted) -> Scenario.
#include "scenarios/scenario_yaml.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "scenarios/scenario_sections.h"

namespace regolith::scenarios {
namespace {

YAML::Node LoadYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

/// Deep merge `over` into `base` in place: maps merge key by key, anything else replaces.
/// Assigning nodes shares them, so the override's line numbers survive for error messages.
void MergeInto(YAML::Node base, const YAML::Node& over) {
  for (auto it = over.begin(); it != over.end(); ++it) {
    const std::string key = it->first.Scalar();
    YAML::Node target = base[key];
    if (target.IsMap() && it->second.IsMap()) {
      MergeInto(target, it->second);
    } else {
      base[key] = it->second;
    }
  }
}

Sweep ParseSweep(MapReader m) {
  Sweep sweep;
  if (!m.node().IsMap()) return sweep;
  m.Get("key", &sweep.key);
  if (sweep.key.empty()) m.FailHere("missing key 'key' (the dotted path that is swept)");
  const YAML::Node values = m.Raw("values");
  if (!values.IsSequence() || values.size() == 0) m.Fail("values", "must be a non-empty list");
  for (size_t i = 0; i < values.size(); ++i) {
    sweep.values.push_back(ScalarAsDouble(m.file(), values[i], m.LineOf("values"),
                                          m.KeyPath("values") + "[" + std::to_string(i) + "]"));
  }
  m.Finish();
  return sweep;
}

/// Sets the node at the dotted `key` path of `root` to `value`; the last map key may be new.
void Substitute(YAML::Node root, const std::string& key, double value, const std::string& file,
                int sweep_line) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  YAML::Node node = root;
  for (size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    const std::string where = "sweep.key: '" + key + "': '" + parts[i] + "' ";
    if (node.IsSequence()) {
      char* end = nullptr;
      const long index = std::strtol(parts[i].c_str(), &end, 10);
      if (*end != '\0' || index < 0 || index >= static_cast<long>(node.size())) {
        throw ScenarioError(file + ":" + std::to_string(sweep_line) + ": " + where +
                            "is not an index of a list of " + std::to_string(node.size()));
      }
      node.reset(node[static_cast<size_t>(index)]);
    } else if (node.IsMap()) {
      const YAML::Node& c = node;
      if (!last && !c[parts[i]].IsDefined()) {
        throw ScenarioError(file + ":" + std::to_string(sweep_line) + ": " + where + "does not exist");
      }
      YAML::Node child = node[parts[i]];
      node.reset(child);
    } else {
      throw ScenarioError(file + ":" + std::to_string(sweep_line) + ": " + where +
                          "is below a plain value");
    }
    if (last) node = value;
  }
}

Scenario ParseRoot(YAML::Node root, const std::string& file, const LoadOptions& options) {
  MapReader m(root, file, "", 1);
  if (!root.IsMap()) m.FailHere("a scenario file must be a map of keys");
  Scenario s;
  s.source_file = file;
  m.Get("name", &s.name);
  m.Get("seed", &s.seed);
  uint64_t epoch_ns = static_cast<uint64_t>(s.start_epoch_ns);
  m.Get("start_epoch_ns", &epoch_ns);  // a non-negative integer, read like the seed
  s.start_epoch_ns = epoch_ns <= uint64_t{kMaxStartEpochNs} ? static_cast<int64_t>(epoch_ns) : -1;  // -1: IsValid names it
  s.terrain = detail::ParseTerrain(m.Child("terrain"), s.seed);
  detail::ParseRig(m.Child("rig"), &s.rig, &s.camera_rate_hz);
  s.render = detail::ParseRender(m.Child("render"), s.seed);
  s.imu = detail::ParseImu(m.Child("imu"));
  if (!m.Has("path")) m.FailHere("missing key 'path'");
  s.path = detail::ParsePath(m.Child("path"));
  s.lighting = detail::ParseLighting(file, m.Raw("lighting"), m.LineOf("lighting"));
  m.Get("max_duration_s", &s.max_duration_s, Bound::NonNegative());
  m.Get("max_frames", &s.max_frames, Bound::NonNegative());
  for (const char* raw : {"slam", "expect"}) {
    MapReader check(m.Raw(raw), file, raw, m.LineOf(raw));  // validates: a map or absent
    (std::string(raw) == "slam" ? s.slam : s.expect) = check.node();
  }
  s.sweep = ParseSweep(m.Child("sweep"));
  m.Raw("quick");  // merged by the caller when asked for; checked there
  m.Finish();
  s.quick = options.quick;
  std::string why;
  if (!s.IsValid(&why)) m.FailHere(why);
  return s;
}

Scenario ParseVariant(const std::string& text, const std::string& file, const LoadOptions& options) {
  YAML::Node root = LoadYaml(text, file);
  if (!root.IsMap()) MapReader(root, file, "", 1).FailHere("a scenario file must be a map of keys");
  const YAML::Node quick = root["quick"];
  if (options.quick && !quick.IsDefined()) {
    // Running the full scenario while reporting "(quick)" would silently mislabel the run.
    throw ScenarioError(file + ": the quick form was asked for (--quick) but the file has no "
                        "'quick:' block");
  }
  if (options.quick) {
    MapReader check(quick, file, "quick", LineOf(root, 1));
    if (check.Has("name") || check.Has("quick")) check.FailHere("may not override name or quick");
    MergeInto(root, quick);
  }
  Scenario s = ParseRoot(root, file, options);
  if (s.sweep.empty()) {
    if (options.sweep_index > 0) {
      throw ScenarioError(file + ": sweep index " + std::to_string(options.sweep_index) +
                          " requested but the file declares no sweep");
    }
    return s;
  }
  const int index = options.sweep_index < 0 ? 0 : options.sweep_index;
  if (index >= static_cast<int>(s.sweep.values.size())) {
    throw ScenarioError(file + ": sweep index " + std::to_string(index) + " out of range (" +
                        std::to_string(s.sweep.values.size()) + " values)");
  }
  const int sweep_line = LineOf(root["sweep"], 1);
  const Sweep sweep = s.sweep;
  Substitute(root, sweep.key, sweep.values[index], file, sweep_line);
  s = ParseRoot(root, file, options);
  s.sweep = sweep;
  s.sweep_index = index;
  std::ostringstream value;
  value << sweep.values[index];
  s.name += "_" + sweep.key.substr(sweep.key.rfind('.') + 1) + "_" + value.str();
  return s;
}

}  // namespace

Scenario ParseScenarioText(const std::string& text, const std::string& file,
                           const LoadOptions& options) {
  // Check every form the file can take, so a broken quick form or sweep value fails now.
  const YAML::Node root = LoadYaml(text, file);
  const bool has_quick = root.IsMap() && root["quick"].IsDefined();
  for (bool quick : {false, true}) {
    if (quick && !has_quick) continue;
    LoadOptions probe{quick, 0};
    const Scenario s = ParseVariant(text, file, probe);
    for (int i = 1; i < SweepVariantCount(s); ++i) ParseVariant(text, file, {quick, i});
  }
  return ParseVariant(text, file, options);
}

Scenario LoadScenario(const std::string& path, const LoadOptions& options) {
  std::ifstream in(path);
  if (!in) {
    throw ScenarioError(path + ": cannot open scenario file (" + std::strerror(errno) + ")");
  }
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenarioText(text.str(), path, options);
}

int SweepVariantCount(const Scenario& scenario) {
  return scenario.sweep.empty() ? 1 : static_cast<int>(scenario.sweep.values.size());
}

}  // namespace regolith::scenarios
