#include "tools/regolith/run_support.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "regolith_build_version.h"

namespace regolith::tools {
namespace {

// stdout and stderr of `argv` (run without a shell) and its exit status. The child dies with
// this process (PR_SET_PDEATHSIG): a `regolith run` killed by its sweep leaves no plotting
// script writing figures into a point folder that the re-run redoes (the sweep's kill test).
// The signal comes when the forking thread ends: call it from the command's main thread.
std::string Capture(const std::vector<std::string>& argv, int* status) {
  *status = -1;
  // Everything the child needs is made before fork: this process runs threads, so the child may
  // only make async-signal-safe calls (no malloc, no stdio) until exec.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  static const char kCannotStart[] = "cannot start the plotting script's interpreter\n";
  int fd[2];
  if (pipe(fd) != 0) return "";
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    return "";
  }
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(128 + SIGKILL);
    dup2(fd[1], 1);
    dup2(fd[1], 2);
    close(fd[0]);
    close(fd[1]);
    execvp(args[0], args.data());
    [[maybe_unused]] const ssize_t written = write(2, kCannotStart, sizeof(kCannotStart) - 1);
    _exit(127);
  }
  close(fd[1]);
  std::string out;
  std::array<char, 256> buf{};
  for (ssize_t n; (n = read(fd[0], buf.data(), buf.size())) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    out.append(buf.data(), static_cast<size_t>(n));
  }
  close(fd[0]);
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  *status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + (WIFSIGNALED(wstatus) ? WTERMSIG(wstatus) : 0);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::string Quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::vector<slam::MatchingStrategy> ParseStrategies(const std::string& list) {
  std::vector<slam::MatchingStrategy> out;
  std::set<std::string> seen;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!seen.insert(item).second) throw std::invalid_argument("--strategies: '" + item + "' given twice");
    try {
      out.push_back(slam::ParseMatchingStrategy(item));
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("--strategies: '" + item + "' is not one of none, 3d, kf, both");
    }
  }
  if (out.empty()) throw std::invalid_argument("--strategies: empty list");
  return out;
}

std::string SoftwareVersion() { return REGOLITH_BUILD_VERSION; }

namespace {

/// Runs tools/<script> with one argument; prints why and returns false when it cannot.
bool RunPythonPlot(const std::string& script_name, const std::string& argument) {
  const std::string script = std::string(REGOLITH_SOURCE_DIR) + "/tools/" + script_name;
  if (!std::filesystem::exists(script)) {
    std::fprintf(stderr, "regolith: no figures: %s not found\n", script.c_str());
    return false;
  }
  int status = 0;
  // Debian's interpreter first: python3-matplotlib belongs to it, not to a user's pyenv/venv.
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string log = Capture({python, script, argument}, &status);
  if (status != 0) {
    std::fprintf(stderr, "regolith: no figures: %s failed: %s\n", script.c_str(), log.c_str());
    return false;
  }
  return true;
}

}  // namespace

bool RunPlotScript(const std::string& out_dir) { return RunPythonPlot("plot_report.py", out_dir + "/report.json"); }

bool RunSweepPlotScript(const std::string& out_dir) { return RunPythonPlot("plot_sweep.py", out_dir); }

bool RunHuntPlotScript(const std::string& out_dir) { return RunPythonPlot("plot_hunt.py", out_dir); }

}  // namespace regolith::tools
