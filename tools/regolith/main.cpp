// The `regolith` command line: one executable, one subcommand per cmd_*.cpp.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "tools/regolith/command.h"

namespace regolith::tools {

std::vector<CommandSpec>& Commands() {
  static std::vector<CommandSpec> commands;
  return commands;
}

Progress::Progress(std::string label, int64_t total)
    : label_(std::move(label)), total_(std::max<int64_t>(total, 1)), tty_(isatty(2) != 0) {}

void Progress::Update(int64_t done) {
  const int percent = static_cast<int>(100 * std::min(done, total_) / total_);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  if (!tty_) {  // a log file: one line per 10 %, so that a CI log or `tail -f` shows the run going on
    if (percent % 10 == 0 && percent < 100)
      std::fprintf(stderr, "%s: %d %% (%lld/%lld)\n", label_.c_str(), percent, static_cast<long long>(done),
                   static_cast<long long>(total_));
    return;
  }
  const int width = 30, filled = percent * width / 100;
  std::fprintf(stderr, "\r%s [%s%s] %lld/%lld", label_.c_str(), std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), static_cast<long long>(done),
               static_cast<long long>(total_));
  std::fflush(stderr);
}

void Progress::Finish() {
  if (tty_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s: done (%lld)\n", label_.c_str(), static_cast<long long>(total_));
}

}  // namespace regolith::tools

int main(int argc, char** argv) {
  using namespace regolith::tools;
  CLI::App app{"regolith: multi-modal loop closing for planetary rovers, tested in simulation"};
  app.require_subcommand(1);
  auto& commands = Commands();
  std::sort(commands.begin(), commands.end(),
            [](const CommandSpec& a, const CommandSpec& b) { return a.name < b.name; });
  std::map<CLI::App*, RunFn> runners;
  for (const auto& command : commands) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    runners[sub] = command.setup(*sub);
  }
  if (argc == 1) {
    std::cout << app.help();
    return 2;
  }
  if (argv[1][0] != '-') {  // CLI11 would only say "A subcommand is required"
    std::vector<std::string> names;
    for (const auto& command : commands) names.push_back(command.name);
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::cerr << "regolith: error: " << UnknownSubcommandMessage(argv[1], names) << "\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // one line on stderr, like every other error
    std::cerr << "regolith: error: " << e.what() << " (see --help)\n";
    return e.get_exit_code() != 0 ? e.get_exit_code() : 2;
  }
  for (auto& [sub, run] : runners) {
    if (!sub->parsed()) continue;
    try {
      return run();
    } catch (const std::exception& e) {
      std::cerr << "regolith " << sub->get_name() << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  return 1;
}
