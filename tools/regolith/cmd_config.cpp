// `regolith config`: the SLAM config description (slam/common/config_fields.h) as a docs table,
// as the default config.yaml, or a config file's values in effect; the scenario sections'
// description (terrain/config_fields.h) as a docs table; and the README refresh of both tables.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "scenarios/config_docs.h"
#include "scenarios/scenario_yaml.h"
#include "scenarios/slam_config_yaml.h"
#include "tools/regolith/command.h"

namespace {

namespace scenarios = regolith::scenarios;

struct ConfigArgs {
  bool docs = false;
  bool scenario_docs = false;
  bool defaults = false;
  std::string file;
  std::string update_readme;
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void UpdateReadme(const std::string& path) {
  const std::string text = ReadAll(path);
  std::string updated;
  try {
    updated = scenarios::ReplaceGeneratedSection(text, scenarios::kScenarioTableBegin, scenarios::kScenarioTableEnd,
                                                 scenarios::ScenarioDocsTable());
    updated = scenarios::ReplaceGeneratedSection(updated, scenarios::kSlamTableBegin, scenarios::kSlamTableEnd,
                                                 scenarios::SlamSettingsDocsTable());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (updated == text) {
    std::cout << path << ": scenario and SLAM config tables up to date\n";
    return;
  }
  std::ofstream out(path);
  if (!(out << updated)) throw std::runtime_error(path + ": cannot write");
  std::cout << path << ": scenario and SLAM config tables regenerated\n";
}

int Run(const ConfigArgs& args) {
  if (args.docs + args.scenario_docs + args.defaults + !args.file.empty() + !args.update_readme.empty() != 1) {
    throw std::invalid_argument(
        "give exactly one of --docs, --scenario-docs, --defaults, --file FILE, --update-readme README");
  }
  if (args.docs) std::cout << scenarios::SlamSettingsDocsTable();
  if (args.scenario_docs) std::cout << scenarios::ScenarioDocsTable();
  if (args.defaults) std::cout << scenarios::SlamSettingsToYaml(scenarios::SlamSettings{}) << "\n";
  if (!args.file.empty()) {
    std::cout << scenarios::SlamSettingsToYaml(scenarios::ReadSlamSettingsFile(args.file)) << "\n";
  }
  if (!args.update_readme.empty()) UpdateReadme(args.update_readme);
  return 0;
}

const regolith::tools::CommandRegistrar kConfig{
    "config", "config description: the SLAM and scenario docs tables, the SLAM defaults, a file's values in effect",
    [](CLI::App& sub) {
      auto args = std::make_shared<ConfigArgs>();
      sub.add_flag("--docs", args->docs, "print the Markdown table of every slam: key (unit, bounds, default)");
      sub.add_flag("--scenario-docs", args->scenario_docs,
                   "print the Markdown table of every terrain/rig/render/imu/path/lighting key of a scenario file");
      sub.add_flag("--defaults", args->defaults, "print the default SLAM config (the slam: map of config.yaml)");
      sub.add_option("--file", args->file, "print the values in effect after applying this slam: YAML file");
      sub.add_option("--update-readme", args->update_readme,
                     "rewrite the generated table between the markers in this README (scenarios/README.md)");
      return [args] { return Run(*args); };
    }};

}  // namespace
