#pragma once
// Points as `regolith run` processes, shared by `regolith sweep` and `regolith hunt`: the
// command of one point, and --emit-jobs (one command line per unfinished point for GNU parallel,
// plus a Slurm job array script running one line per task).
#include <string>
#include <vector>

namespace regolith::tools {

/// This executable's path (/proc/self/exe); throws when it cannot be found.
std::string SelfExe();
/// OUT/frame_cache as an absolute path: the frame cache the points of one sweep or hunt share,
/// so that points with a common first pass render it once (scenarios/frame_cache.h).
std::string FrameCacheDir(const std::string& out);
/// `exe run FOLDER/scenario.yaml --out FOLDER --strategies LIST [--frame-cache DIR]`.
std::vector<std::string> RunArgv(const std::string& exe, const std::string& folder, const std::string& strategies,
                                 const std::string& frame_cache = "");

/// Writes one `timeout … regolith run …` line per folder without a complete run into `file`, and
/// the Slurm array script `sbatch` (one task per line). Returns the number of lines written.
/// Throws naming a file it cannot write.
/// A non-empty frame_cache is passed to every line as --frame-cache (scenarios/frame_cache.h).
int EmitRunJobs(const std::vector<std::string>& folders, const std::string& strategies, double timeout_s,
                const std::string& job_name, const std::string& file, const std::string& sbatch,
                const std::string& frame_cache = "");

}  // namespace regolith::tools
