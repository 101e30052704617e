#pragma once
// Scenario YAML <-> Scenario. The only place the scenario schema is parsed (DESIGN.md §2).
// Every key is documented in README.md "Scenario files". Errors are ScenarioError with one line
// "file:line: key.path: what".
#include <string>

#include "scenarios/scenario.h"
#include "scenarios/yaml_reader.h"

namespace regolith::scenarios {

struct LoadOptions {
  bool quick = false;     ///< apply the file's `quick:` overrides (the short CI form); an error
                          ///< if the file has no `quick:` block
  int sweep_index = -1;   ///< apply sweep value #i; -1 = the first value if the file has a sweep
};

/// Reads and validates a scenario file. Also checks that the quick form and every sweep variant
/// parse, so a broken variant fails early. Throws ScenarioError (missing file included).
Scenario LoadScenario(const std::string& path, const LoadOptions& options = {});
/// Same from YAML text; `file_label` names the source in error messages.
Scenario ParseScenarioText(const std::string& yaml_text, const std::string& file_label,
                           const LoadOptions& options = {});

/// Number of variants a scenario file expands to (1 without a sweep).
int SweepVariantCount(const Scenario& scenario);

/// Every value in effect as YAML, in the schema LoadScenario reads (sweep and quick resolved).
std::string ScenarioToYaml(const Scenario& scenario);
/// Writes ScenarioToYaml to `path`; throws std::runtime_error naming the file on failure.
void WriteScenarioYaml(const Scenario& scenario, const std::string& path);

}  // namespace regolith::scenarios
