// libFuzzer target: the scenario YAML reader (scenarios/scenario_yaml.h), full and quick form.
// Beyond the shared contract (fuzz_support.h): a scenario that parses is written back with every
// value in effect (ScenarioToYaml, what sweeps and hunts write), and the written text parses and
// is a fixed point from its second write on (the first may move a radian default such as 0.3 rad,
// which no degree text gives exactly, by an ulp: test_scenario_fields.cpp).
#include <cstdint>
#include <string>

#include "scenarios/scenario_yaml.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const std::string kFile = REGOLITH_SOURCE_DIR "/scenarios/fuzz_input.yaml";

void CheckRoundTrip(const regolith::scenarios::Scenario& scenario) {
  using namespace regolith::scenarios;
  std::string written, again;
  try {
    written = ScenarioToYaml(ParseScenarioText(ScenarioToYaml(scenario), kFile));
    again = ScenarioToYaml(ParseScenarioText(written, kFile));
  } catch (const std::exception& e) {
    regolith::fuzz::Broken("a scenario written by ScenarioToYaml parses", e.what());
  }
  if (again == written) return;
  size_t line = 1, i = 0;
  for (; i < written.size() && i < again.size() && written[i] == again[i]; ++i) line += written[i] == '\n';
  const auto line_at = [i](const std::string& text) {
    const size_t begin = text.rfind('\n', i == 0 ? 0 : i - 1);
    const size_t from = begin == std::string::npos ? 0 : begin + 1;
    return text.substr(from, text.find('\n', from) - from);
  };
  regolith::fuzz::Broken("ScenarioToYaml is a fixed point of parsing",
                         "line " + std::to_string(line) + " written '" + line_at(written) + "', re-written '" +
                             line_at(again) + "'");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (bool quick : {false, true}) {
    regolith::scenarios::LoadOptions options;
    options.quick = quick;
    try {
      CheckRoundTrip(regolith::scenarios::ParseScenarioText(text, kFile, options));
    } catch (const std::exception& e) {
      regolith::fuzz::CheckNamesFile(e, kFile);
    }
  }
  return 0;
}
