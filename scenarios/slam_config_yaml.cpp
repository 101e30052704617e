#include "scenarios/slam_config_yaml.h"

#include <fstream>

#include "scenarios/config_docs.h"
#include "scenarios/config_yaml.h"

namespace regolith::scenarios {

bool SlamSettings::IsValid(std::string* why) const {
  return slam::config::Validate(*this, why) && pipeline.IsValid(why);
}

void ApplySlamOverrides(const YAML::Node& node, const std::string& file, SlamSettings* s) {
  MapReader r(node, file, "slam");
  YamlFieldReader::ReadFields(&r, *s);
}

SlamSettings ReadSlamSettingsFile(const std::string& path, SlamSettings defaults) {
  std::ifstream probe(path);
  if (!probe) throw ScenarioError(path + ": cannot open SLAM config file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  ApplySlamOverrides(root, path, &defaults);
  return defaults;
}

YAML::Node SlamSettingsToYaml(const SlamSettings& s) { return FieldsToYaml(s); }

std::string SlamSettingsDocsTable() { return MarkdownTable(DescribeFields(SlamSettings{}, "slam")); }

}  // namespace regolith::scenarios
