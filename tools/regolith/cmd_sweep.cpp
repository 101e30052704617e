// `regolith sweep SWEEP.yaml --out OUT [--jobs N] [--quick] [--list] [--emit-jobs FILE]` and
// `regolith aggregate OUT` (issue 10): a grid of scenarios, each an ordinary `regolith run` in
// its own process (OUT/points/<name>/), gathered into sweep.csv, curves.csv, plots, sweep.md
// and one failure index. Re-running resumes; --emit-jobs hands the points to GNU parallel or Slurm.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "scenarios/sweep.h"
#include "scenarios/sweep_aggregate.h"
#include "scenarios/sweep_runner.h"
#include "tools/regolith/command.h"
#include "tools/regolith/point_jobs.h"
#include "tools/regolith/render_io.h"
#include "tools/regolith/run_support.h"

namespace regolith::tools {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string sweep;
  std::string out;
  int jobs = 1;
  bool quick = false;
  bool list = false;
  std::string emit_jobs;
  int timeout_s = 0;
  std::string strategies;
  bool no_frame_cache = false;
  bool keep_frame_cache = false;
};

std::string Minutes(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f min", s / 60.0);
  return buf;
}

void PrintProgress(const scenarios::SweepProgress& p) {
  std::fprintf(stderr, "sweep: %d/%d done (%d skipped as complete), %d running, %d failed, %s elapsed%s\n",
               p.done + p.skipped + p.failed, p.total, p.skipped, p.running, p.failed, Minutes(p.elapsed_s).c_str(),
               p.remaining_s >= 0 ? (", ~" + Minutes(p.remaining_s) + " left").c_str() : "");
}

int Aggregate(const std::string& out) {
  const scenarios::SweepAggregate a = scenarios::AggregateSweep(out);
  RunSweepPlotScript(out);
  scenarios::WriteSweepMarkdown(out, a);
  std::printf("%d points: %d complete, %d failed, %d missing; %d failure cases\n", a.points, a.complete, a.failed,
              a.missing, a.failure_cases);
  for (const std::string& line : a.incomplete) std::printf("  %s\n", line.c_str());
  std::printf("sweep: %s/sweep.md, %s/sweep.csv\n", out.c_str(), out.c_str());
  return 0;
}

void EmitJobs(const scenarios::SweepSpec& spec, const std::vector<scenarios::SweepPoint>& points,
              const std::string& out, const std::string& file, const std::string& frame_cache) {
  std::vector<std::string> folders;
  for (const auto& p : points) folders.push_back(scenarios::PointFolder(out, p));
  const std::string sbatch = out + "/sweep.sbatch";
  const int emitted = EmitRunJobs(folders, spec.strategies, spec.timeout_s, spec.name, file, sbatch, frame_cache);
  std::printf("%d jobs in %s (%zu points, %zu complete)\n", emitted, file.c_str(), points.size(),
              points.size() - static_cast<size_t>(emitted));
  std::printf("run them: parallel --jobs 2 < %s   (or: sbatch %s), then: regolith aggregate %s\n", file.c_str(),
              sbatch.c_str(), out.c_str());
}

int Sweep(const SweepArgs& args) {
  scenarios::SweepSpec spec = scenarios::LoadSweep(args.sweep, args.quick);
  if (args.timeout_s > 0) spec.timeout_s = args.timeout_s;
  if (!args.strategies.empty()) {
    ParseStrategies(args.strategies);  // validates
    spec.strategies = args.strategies;
  }
  const std::vector<scenarios::SweepPoint> points = scenarios::ExpandSweep(spec);
  if (args.list) {
    for (const auto& p : points) std::printf("%s\n", p.name.c_str());
    if (args.out.empty()) return 0;
  }
  if (args.out.empty()) throw std::invalid_argument("--out is required (unless --list)");
  PrepareWritableFolder(args.out);
  scenarios::WriteSweepPoints(spec, points, args.out);
  if (args.list) {
    std::printf("%zu point scenarios in %s/points/<name>/scenario.yaml (run one: regolith run FILE --out DIR)\n",
                points.size(), args.out.c_str());
    return 0;
  }
  if (!args.emit_jobs.empty()) {
    EmitJobs(spec, points, args.out, args.emit_jobs, args.no_frame_cache ? "" : FrameCacheDir(args.out));
    return 0;
  }
  const std::string exe = SelfExe();
  const std::string frame_cache = args.no_frame_cache ? "" : FrameCacheDir(args.out);
  std::vector<scenarios::PointJob> jobs;
  for (const auto& p : points) {
    const std::string folder = scenarios::PointFolder(args.out, p);
    jobs.push_back({p.name, folder, RunArgv(exe, folder, spec.strategies, frame_cache)});
  }
  scenarios::RunnerOptions options;
  options.jobs = args.jobs;
  options.timeout_s = spec.timeout_s;
  options.progress = PrintProgress;
  std::printf("sweep %s: %zu points, %d at a time, %s per point at most\n", spec.name.c_str(), points.size(),
              args.jobs, Minutes(spec.timeout_s).c_str());
  const auto outcomes = scenarios::RunPoints(jobs, options);
  int failed = 0;
  for (const auto& o : outcomes) {
    if (o.status != scenarios::PointOutcome::Status::kFailed && o.status != scenarios::PointOutcome::Status::kTimedOut)
      continue;
    ++failed;
    std::fprintf(stderr, "sweep: point %s %s (exit %d), log %s\n", o.name.c_str(), scenarios::StatusName(o.status),
                 o.exit_code, o.log.c_str());
  }
  if (!frame_cache.empty() && !args.keep_frame_cache && failed == 0) {
    std::error_code ec;  // every point is complete: nothing will read the frames again
    fs::remove_all(frame_cache, ec);
  }
  Aggregate(args.out);
  return failed > 0 ? 3 : 0;
}

const CommandRegistrar kSweep{
    "sweep", "Run a grid of scenarios (a sweep file) in parallel processes; recall curves, failure index",
    [](CLI::App& sub) -> RunFn {
      auto args = std::make_shared<SweepArgs>();
      sub.add_option("sweep", args->sweep, "Sweep YAML file (e.g. scenarios/sweeps/sun_sweep.yaml)")->required();
      sub.add_option("--out", args->out, "Output folder (points/<name>/ per grid point)");
      sub.add_option("--jobs", args->jobs, "Points run at once")->check(IntegerIn(1, 256))->capture_default_str();
      sub.add_flag("--quick", args->quick, "Use the sweep's quick: block and the base's quick form (CI)");
      sub.add_flag("--list", args->list, "Print the grid points; with --out also write their scenario files");
      sub.add_option("--emit-jobs", args->emit_jobs,
                     "Write one `regolith run` command per unfinished point to this file (GNU parallel, Slurm) "
                     "and OUT/sweep.sbatch; runs nothing");
      sub.add_option("--timeout-s", args->timeout_s, "Wall-time limit per point, overrides the file's timeout_s [s]")
          ->check(IntegerIn(1, 7 * 24 * 3600));
      sub.add_option("--strategies", args->strategies, "Override the file's strategies (comma-separated)");
      sub.add_flag("--no-frame-cache", args->no_frame_cache,
                   "Render every frame of every point (default: points share OUT/frame_cache, so frames that "
                   "several points render identically, e.g. a common first pass, are rendered once)");
      sub.add_flag("--keep-frame-cache", args->keep_frame_cache,
                   "Keep OUT/frame_cache after a sweep whose points all completed (default: removed)");
      return [args] { return Sweep(*args); };
    }};

const CommandRegistrar kAggregate{
    "aggregate", "Build sweep.csv, curves.csv, plots, sweep.md and the failure index from a sweep folder",
    [](CLI::App& sub) -> RunFn {
      auto out = std::make_shared<std::string>();
      sub.add_option("out", *out, "Sweep output folder (holds sweep.json and points/)")->required();
      return [out] { return Aggregate(*out); };
    }};

}  // namespace
}  // namespace regolith::tools
