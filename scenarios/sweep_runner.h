#pragma once
// Runs sweep points as child processes on this machine (issue 10): at most `jobs` at once, each
// with its output in `<folder>/log.txt` and a wall-time limit. A point that exits non-zero,
// is killed or runs out of time is recorded as failed (`<folder>/failed.json`) and the others go
// on. Points whose folder already holds a complete run of its current scenario are skipped, so
// re-running a sweep resumes it. POSIX (fork/exec, process groups).
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace regolith::scenarios {

/// One point to run: its folder and the command (argv[0] is an executable path).
struct PointJob {
  std::string name;
  std::string folder;
  std::vector<std::string> argv;
};

struct PointOutcome {
  std::string name;
  enum class Status { kDone, kSkipped, kFailed, kTimedOut } status = Status::kFailed;
  int exit_code = 0;          ///< exit status, or 128 + signal when killed
  double wall_s = 0.0;        ///< wall time of this run (0 when skipped) [s]
  std::string log;            ///< the log file
};
const char* StatusName(PointOutcome::Status status);

/// Counts for a progress line.
struct SweepProgress {
  int total = 0, done = 0, skipped = 0, failed = 0, running = 0;
  double elapsed_s = 0.0;
  double remaining_s = -1.0;  ///< estimate from the finished points; < 0 = not known yet
};

struct RunnerOptions {
  int jobs = 1;                ///< processes at once [-]
  double timeout_s = 3600.0;   ///< wall-time limit per point [s]
  double poll_s = 0.1;         ///< how often children are checked [s]
  std::function<void(const SweepProgress&)> progress;  ///< called whenever a count changes
};

/// True when `folder` holds a finished `regolith run`: report.json that parses, with strategies,
/// and report.md, not older than the folder's scenario.yaml (if any; WriteSweepPoints rewrites
/// that only when the point changed, so a changed sweep re-runs the points it changed).
/// With `report`, a complete point's parsed report.json is moved there (read once, not twice).
bool PointComplete(const std::string& folder, nlohmann::json* report = nullptr);

/// Runs the jobs (skipping complete ones); outcomes in job order.
std::vector<PointOutcome> RunPoints(const std::vector<PointJob>& jobs, const RunnerOptions& options);

}  // namespace regolith::scenarios
