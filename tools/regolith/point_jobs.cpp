#include "tools/regolith/point_jobs.h"

#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "scenarios/sweep_runner.h"
#include "tools/regolith/run_support.h"

namespace regolith::tools {

namespace fs = std::filesystem;

std::string SelfExe() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw std::runtime_error("cannot find the regolith executable (/proc/self/exe)");
  return std::string(buf, static_cast<size_t>(n));
}

std::string FrameCacheDir(const std::string& out) { return fs::absolute(out).lexically_normal().string() + "/frame_cache"; }

std::vector<std::string> RunArgv(const std::string& exe, const std::string& folder, const std::string& strategies,
                                 const std::string& frame_cache) {
  std::vector<std::string> argv{exe, "run", folder + "/scenario.yaml", "--out", folder, "--strategies", strategies};
  if (!frame_cache.empty()) argv.insert(argv.end(), {"--frame-cache", frame_cache});
  return argv;
}

int EmitRunJobs(const std::vector<std::string>& folders, const std::string& strategies, double timeout_s,
                const std::string& job_name, const std::string& file, const std::string& sbatch,
                const std::string& frame_cache) {
  const std::string exe = SelfExe();
  std::ofstream lines(file);
  int emitted = 0;
  char timeout[32];
  std::snprintf(timeout, sizeof(timeout), "%.0f", timeout_s);
  for (const std::string& f : folders) {
    const std::string folder = fs::absolute(f).lexically_normal().string();
    if (scenarios::PointComplete(folder)) continue;
    lines << "timeout -k 10 " << timeout << " " << Quoted(exe) << " run " << Quoted(folder + "/scenario.yaml")
          << " --out " << Quoted(folder) << " --strategies " << strategies
          << (frame_cache.empty() ? "" : " --frame-cache " + Quoted(frame_cache)) << " > " << Quoted(folder + "/log.txt")
          << " 2>&1\n";
    ++emitted;
  }
  if (!lines) throw std::runtime_error("cannot write " + file);
  const std::string jobs = fs::absolute(file).lexically_normal().string();
  std::ofstream sb(sbatch);
  sb << "#!/bin/bash\n"
     << "# Slurm job array of " << job_name << ": one line of " << jobs << " per task.\n"
     << "#SBATCH --job-name=" << job_name << "\n#SBATCH --array=1-" << std::max(emitted, 1) << "\n"
     << "#SBATCH --cpus-per-task=2\n#SBATCH --time=" << static_cast<long>(timeout_s / 60 + 5) << "\n"
     << "#SBATCH --output=" << fs::absolute(sbatch).parent_path().lexically_normal().string() << "/slurm-%A_%a.log\n"
     << "set -euo pipefail\n"
     << "bash -c \"$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << Quoted(jobs) << ")\"\n";
  if (!sb) throw std::runtime_error("cannot write " + sbatch);
  return emitted;
}

}  // namespace regolith::tools
