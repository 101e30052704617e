// `regolith bench <name>`: one sub-subcommand per registered benchmark (bench.h).
#include <algorithm>
#include <map>
#include <memory>

#include "tools/regolith/bench.h"

namespace regolith::tools {

std::vector<CommandSpec>& Benches() {
  static std::vector<CommandSpec> benches;
  return benches;
}

namespace {

const CommandRegistrar kBench{"bench", "Benchmarks (ratios against a baseline measured in the same run)",
                              [](CLI::App& sub) {
                                sub.require_subcommand(1);
                                auto runners = std::make_shared<std::map<CLI::App*, RunFn>>();
                                auto& benches = Benches();
                                std::sort(benches.begin(), benches.end(),
                                          [](const CommandSpec& a, const CommandSpec& b) { return a.name < b.name; });
                                for (const CommandSpec& bench : benches) {
                                  CLI::App* b = sub.add_subcommand(bench.name, bench.description);
                                  (*runners)[b] = bench.setup(*b);
                                }
                                return [runners] {
                                  for (auto& [b, run] : *runners)
                                    if (b->parsed()) return run();
                                  return 1;
                                };
                              }};

}  // namespace
}  // namespace regolith::tools
