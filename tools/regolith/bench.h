#pragma once
// Sub-subcommands of `regolith bench`. Each bench_<name>.cpp registers one, like the subcommands:
//
//   static const regolith::tools::BenchRegistrar kRender{"render", "Renderer vs bare Embree",
//       [](CLI::App& sub) { /* add options */ return [=] { /* run; print "key: value" lines */ return 0; }; }};
//
// Benchmarks print `name: value` lines, with ratios against a baseline measured in the same run.
#include <vector>

#include "tools/regolith/command.h"

namespace regolith::tools {

std::vector<CommandSpec>& Benches();

struct BenchRegistrar {
  BenchRegistrar(std::string name, std::string description, SetupFn setup) {
    Benches().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace regolith::tools
