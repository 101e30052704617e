// Sweep points as child processes: fork/exec in their own process group, output to log.txt,
// timeouts by SIGTERM then SIGKILL to the group. A point dies with the sweep that started it
// (PR_SET_PDEATHSIG), so a sweep killed outright (SIGKILL, the OOM killer, a cluster's
// preemption) leaves no orphan writing into a folder that the next run redoes.
#include "scenarios/sweep_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <stdexcept>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace regolith::scenarios {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Starts `job` with stdout and stderr to its log; returns the child's pid (-1 on failure).
pid_t Start(const PointJob& job, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid > 0) setpgid(pid, pid);  // also here: no race with a timeout right after the fork
  if (pid != 0) return pid;
  setpgid(0, 0);  // its own group: a timeout kills the point's children too
  // Its own group also means a signal to the sweep's group does not reach it: tie it to the sweep.
  // (The signal comes when the forking thread ends: RunPoints runs on the command's main thread.)
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(128 + SIGKILL);  // the sweep died before the line above
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
  }
  execv(argv[0], argv.data());
  std::fprintf(stderr, "cannot start %s: %s\n", argv[0], std::strerror(errno));
  _exit(127);
}

volatile std::sig_atomic_t g_interrupted = 0;
void OnInterrupt(int) { g_interrupted = 1; }

/// SIGINT / SIGTERM handlers for the life of a sweep: the children run in their own process
/// groups, so a Ctrl-C would not reach them; the loop forwards it instead.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted = 0;
    struct sigaction sa = {};
    sa.sa_handler = OnInterrupt;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ = {}, old_term_ = {};
};

struct Running {
  size_t index = 0;
  pid_t pid = -1;
  Clock::time_point start;
  bool terminated = false;   ///< SIGTERM sent on timeout
  Clock::time_point term_time;
};

void WriteFailure(const PointJob& job, const PointOutcome& o) {
  const nlohmann::json j = {{"status", StatusName(o.status)}, {"exit_code", o.exit_code},
                            {"wall_s", o.wall_s}, {"log", "log.txt"}};
  std::ofstream(fs::path(job.folder) / "failed.json") << j.dump(1) << "\n";
}

PointOutcome Finish(const PointJob& job, const Running& r, int status) {
  PointOutcome o;
  o.name = job.name;
  o.wall_s = Since(r.start);
  o.log = (fs::path(job.folder) / "log.txt").string();
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  if (r.terminated) {
    o.status = PointOutcome::Status::kTimedOut;
  } else if (o.exit_code == 0 && PointComplete(job.folder)) {
    o.status = PointOutcome::Status::kDone;
  } else {
    o.status = PointOutcome::Status::kFailed;
  }
  std::error_code ec;
  if (o.status == PointOutcome::Status::kDone) fs::remove(fs::path(job.folder) / "failed.json", ec);
  else WriteFailure(job, o);
  return o;
}

}  // namespace

const char* StatusName(PointOutcome::Status status) {
  switch (status) {
    case PointOutcome::Status::kDone: return "done";
    case PointOutcome::Status::kSkipped: return "skipped";
    case PointOutcome::Status::kFailed: return "failed";
    case PointOutcome::Status::kTimedOut: return "timed_out";
  }
  return "failed";
}

bool PointComplete(const std::string& folder, nlohmann::json* report_out) {
  const fs::path dir(folder);
  std::error_code ec;
  if (!fs::is_regular_file(dir / "report.md", ec)) return false;
  std::ifstream in(dir / "report.json");
  if (!in) return false;
  nlohmann::json report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (report.is_discarded() || !report.contains("strategies") || !report["strategies"].is_object()) return false;
  if (fs::exists(dir / "scenario.yaml", ec) &&
      fs::last_write_time(dir / "report.json", ec) < fs::last_write_time(dir / "scenario.yaml", ec))
    return false;
  if (report_out) *report_out = std::move(report);
  return true;
}

std::vector<PointOutcome> RunPoints(const std::vector<PointJob>& jobs, const RunnerOptions& options) {
  std::vector<PointOutcome> outcomes(jobs.size());
  SweepProgress progress;
  progress.total = static_cast<int>(jobs.size());
  const Clock::time_point t0 = Clock::now();
  std::vector<size_t> queue;
  for (size_t i = 0; i < jobs.size(); ++i) {
    outcomes[i].name = jobs[i].name;
    if (PointComplete(jobs[i].folder)) {
      outcomes[i].status = PointOutcome::Status::kSkipped;
      ++progress.skipped;
    } else {
      queue.push_back(i);
    }
  }
  const auto report = [&](const std::vector<Running>& running, double finished_wall_s, int finished) {
    progress.running = static_cast<int>(running.size());
    progress.elapsed_s = Since(t0);
    const int left = static_cast<int>(queue.size()) + progress.running;
    progress.remaining_s = finished > 0 ? finished_wall_s / finished * left / std::max(1, options.jobs) : -1.0;
    if (options.progress) options.progress(progress);
  };
  const InterruptGuard guard;
  std::vector<Running> running;
  double finished_wall_s = 0.0;
  int finished = 0;
  size_t next = 0;
  report(running, 0.0, 0);
  while (next < queue.size() || !running.empty()) {
    if (g_interrupted) {
      for (const Running& r : running) kill(-r.pid, SIGTERM);
      for (const Running& r : running) waitpid(r.pid, nullptr, 0);
      throw std::runtime_error("interrupted: " + std::to_string(running.size()) +
                               " running points stopped; re-run the same command to resume");
    }
    bool changed = false;
    while (next < queue.size() && static_cast<int>(running.size()) < std::max(1, options.jobs)) {
      const PointJob& job = jobs[queue[next]];
      std::error_code ec;
      fs::create_directories(job.folder, ec);
      for (const char* old : {"report.json", "report.md", "failed.json"}) fs::remove(fs::path(job.folder) / old, ec);
      Running r;
      r.index = queue[next++];
      r.start = Clock::now();
      r.pid = Start(job, (fs::path(job.folder) / "log.txt").string());
      if (r.pid < 0) {
        PointOutcome o;
        o.name = job.name;
        o.exit_code = 127;
        outcomes[r.index] = o;
        WriteFailure(job, o);
        ++progress.failed;
      } else {
        running.push_back(r);
      }
      changed = true;
    }
    for (size_t k = 0; k < running.size();) {
      Running& r = running[k];
      int status = 0;
      if (waitpid(r.pid, &status, WNOHANG) == r.pid) {
        const PointOutcome o = Finish(jobs[r.index], r, status);
        outcomes[r.index] = o;
        (o.status == PointOutcome::Status::kDone ? progress.done : progress.failed) += 1;
        finished_wall_s += o.wall_s;
        ++finished;
        running.erase(running.begin() + static_cast<long>(k));
        changed = true;
        continue;
      }
      if (!r.terminated && Since(r.start) > options.timeout_s) {
        kill(-r.pid, SIGTERM);
        r.terminated = true;
        r.term_time = Clock::now();
      } else if (r.terminated && Since(r.term_time) > 5.0) {
        kill(-r.pid, SIGKILL);
      }
      ++k;
    }
    if (changed) report(running, finished_wall_s, finished);
    if (!running.empty()) std::this_thread::sleep_for(std::chrono::duration<double>(options.poll_s));
  }
  return outcomes;
}

}  // namespace regolith::scenarios
