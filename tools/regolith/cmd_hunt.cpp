// `regolith hunt HUNT.yaml --budget N --out OUT [--jobs J] [--quick] [--emit-jobs FILE]`
// (issue 34): searches a scenario space for loop-closing failures, each point an ordinary
// `regolith run` in its own process (OUT/points/<name>/, as the sweep runs them), shrinks every
// failure toward the base and writes OUT/failures/<id>/scenario.yaml, the boundary and hunt.md.
// Re-running resumes; --emit-jobs hands out the points the hunt needs next and stops.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "scenarios/hunt.h"
#include "scenarios/hunt_promote.h"
#include "scenarios/hunt_report.h"
#include "scenarios/hunt_run.h"
#include "scenarios/sweep_runner.h"
#include "scenarios/text_file.h"
#include "tools/regolith/command.h"
#include "tools/regolith/point_jobs.h"
#include "tools/regolith/render_io.h"
#include "tools/regolith/run_support.h"

namespace regolith::tools {
namespace {

namespace fs = std::filesystem;

struct HuntArgs {
  std::string hunt;
  std::string out;
  int budget = 8;
  int jobs = 1;
  bool quick = false;
  std::string emit_jobs;
  int timeout_s = 0;
  int max_skipped_frames = 0;
  std::string promote;                         ///< OUT/failures/ID to copy into the corpus
  std::string corpus = "scenarios/regressions";  ///< the corpus folder
  bool no_frame_cache = false;
  bool keep_frame_cache = false;
};

std::string TodayUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char date[16];
  std::strftime(date, sizeof(date), "%Y-%m-%d", &tm);
  return date;
}

int Promote(const HuntArgs& args) {
  const scenarios::PromotedEntry e = scenarios::PromoteFailure(args.promote, args.corpus, TodayUtc());
  YAML::Emitter expect;
  expect << YAML::Flow << e.expect;
  std::printf("promoted %s -> %s\nexpect: %s\n", args.promote.c_str(), e.file.c_str(), expect.c_str());
  std::printf("replay: regolith run %s --out OUT (exit 0 today); CI replays it (tests/scenarios/regressions)\n",
              e.file.c_str());
  return 0;
}

bool NotOlder(const fs::path& file, const fs::path& than) {
  std::error_code ec;
  return fs::exists(file, ec) && fs::last_write_time(file, ec) >= fs::last_write_time(than, ec);
}

/// Runs hunt points as `regolith run` processes (or emits them) and judges their reports.
class ProcessEvaluator {
 public:
  ProcessEvaluator(const scenarios::HuntSpec& spec, const HuntArgs& args)
      : spec_(spec), args_(args), exe_(SelfExe()), frame_cache_(args.no_frame_cache ? "" : FrameCacheDir(args.out)) {}

  std::vector<scenarios::PointVerdict> operator()(const std::vector<scenarios::HuntPoint>& batch) const {
    std::vector<std::string> pending;
    std::vector<scenarios::PointJob> jobs;
    for (const auto& p : batch) {
      const std::string folder = Folder(p.name);
      fs::create_directories(folder);
      scenarios::WriteTextFile(folder + "/scenario.yaml", scenarios::HuntPointYaml(spec_, p.values, p.name));
      const nlohmann::json pj = {{"name", p.name}, {"phase", p.phase}, {"values", p.values}};
      scenarios::WriteTextFile(folder + "/point.json", pj.dump(1) + "\n");
      if (scenarios::PointComplete(folder) || Crashed(folder)) continue;
      pending.push_back(folder);
      jobs.push_back({p.name, folder, RunArgv(exe_, folder, spec_.StrategyList(), frame_cache_)});
    }
    if (!args_.emit_jobs.empty() && !pending.empty()) {
      const int n = EmitRunJobs(pending, spec_.StrategyList(), spec_.timeout_s, spec_.name, args_.emit_jobs,
                                args_.out + "/hunt.sbatch", frame_cache_);
      throw scenarios::HuntPending(std::to_string(n) + " jobs of the next batch in " + args_.emit_jobs +
                                   "; run them (parallel --jobs 2 < " + args_.emit_jobs + ", or sbatch " + args_.out +
                                   "/hunt.sbatch), then run this command again");
    }
    if (!jobs.empty()) {
      scenarios::RunnerOptions options;
      options.jobs = args_.jobs;
      options.timeout_s = spec_.timeout_s;
      options.progress = [](const scenarios::SweepProgress& p) {
        std::fprintf(stderr, "hunt: batch %d/%d done, %d running, %d failed, %.1f min elapsed\n",
                     p.done + p.skipped + p.failed, p.total, p.running, p.failed, p.elapsed_s / 60.0);
      };
      scenarios::RunPoints(jobs, options);
    }
    std::vector<scenarios::PointVerdict> verdicts;
    for (const auto& p : batch) verdicts.push_back(Judge(p));
    return verdicts;
  }

 private:
  std::string Folder(const std::string& name) const { return args_.out + "/points/" + name; }

  /// A finished run without a complete report: failed.json of the runner, or under --emit-jobs
  /// a log of an external run, not older than the point's scenario.
  bool Crashed(const std::string& folder) const {
    const fs::path scenario = fs::path(folder) / "scenario.yaml";
    return NotOlder(fs::path(folder) / "failed.json", scenario) ||
           (!args_.emit_jobs.empty() && NotOlder(fs::path(folder) / "log.txt", scenario));
  }

  scenarios::PointVerdict Judge(const scenarios::HuntPoint& p) const {
    const std::string folder = Folder(p.name);
    nlohmann::json report;
    if (scenarios::PointComplete(folder, &report)) return scenarios::JudgeReport(spec_, report, args_.max_skipped_frames);
    std::string what = "no complete report";
    std::ifstream in(folder + "/failed.json");
    const nlohmann::json failed = nlohmann::json::parse(in, nullptr, false);
    if (!failed.is_discarded() && failed.is_object())
      what = failed.value("status", std::string("failed")) + ", exit " + std::to_string(failed.value("exit_code", -1));
    return scenarios::CrashVerdict(spec_, what + " (log " + folder + "/log.txt)");
  }

  const scenarios::HuntSpec& spec_;
  const HuntArgs& args_;
  std::string exe_;
  std::string frame_cache_;  ///< shared by the points: frames two points render alike are rendered once
};

int Hunt(const HuntArgs& args) {
  scenarios::HuntSpec spec = scenarios::LoadHunt(args.hunt, args.quick);
  if (args.timeout_s > 0) spec.timeout_s = args.timeout_s;
  PrepareWritableFolder(args.out);
  scenarios::HuntOptions options;
  options.budget = args.budget;
  options.batch = args.jobs;
  options.max_skipped_frames = args.max_skipped_frames;
  std::printf("hunt %s: budget %d, %zu keys, strategies %s, %d at a time%s\n", spec.name.c_str(), args.budget,
              spec.keys.size(), spec.StrategyList().c_str(), args.jobs, spec.quick ? ", quick form" : "");
  scenarios::HuntResult result;
  try {
    result = scenarios::RunHunt(spec, options, ProcessEvaluator(spec, args));
  } catch (const scenarios::HuntPending& pending) {
    std::printf("%s\n", pending.what());
    return 0;
  }
  if (!args.no_frame_cache && !args.keep_frame_cache) {
    std::error_code ec;  // the hunt is complete: nothing will read the frames again
    fs::remove_all(FrameCacheDir(args.out), ec);
  }
  scenarios::WriteHuntResults(spec, result, args.out, args.max_skipped_frames);
  RunHuntPlotScript(args.out);
  scenarios::WriteHuntMarkdown(spec, result, args.out, args.budget);
  int failing = 0;
  for (const auto& v : result.verdicts) failing += v.failed() ? 1 : 0;
  std::printf("%zu runs, %d failing; %zu failures shrunk\n", result.points.size(), failing, result.failures.size());
  for (const auto& f : result.failures) {
    const std::string where = f.duplicate_of.empty() ? args.out + "/failures/" + f.id + "/scenario.yaml"
                                                     : "same as " + f.duplicate_of;
    std::printf("  %s (from %s): %s\n", f.id.c_str(), f.origin.c_str(), where.c_str());
  }
  for (const auto& row : scenarios::HuntBoundaries(spec, result)) {
    const auto& e = row.estimate;
    std::printf("  boundary %s %s: %s", row.key.c_str(), row.strategy.c_str(), scenarios::BoundaryStatusName(e.status));
    if (e.status == scenarios::BoundaryEstimate::Status::kFound) std::printf(" at %.4g (%.4g - %.4g)", e.value, e.lo, e.hi);
    std::printf(", %d samples\n", e.samples);
  }
  std::printf("hunt: %s/hunt.md\n", args.out.c_str());
  return 0;
}

const CommandRegistrar kHunt{
    "hunt", "Search a scenario space for loop-closing failures, shrink each toward the base scenario",
    [](CLI::App& sub) -> RunFn {
      auto args = std::make_shared<HuntArgs>();
      sub.add_option("hunt", args->hunt, "Hunt YAML file (e.g. scenarios/hunts/kf_sun_hunt.yaml)");
      sub.add_option("--out", args->out, "Output folder (points/<name>/ per run, failures/<id>/ per shrunk failure)");
      sub.add_option("--promote", args->promote,
                     "Copy a shrunk failure (OUT/failures/ID) into the regression corpus with an expect: block "
                     "recording today's outcome, and stop");
      sub.add_option("--corpus", args->corpus, "The regression corpus folder of --promote")->capture_default_str();
      sub.add_option("--budget", args->budget, "Points sampled (design + boundary search; shrinking runs extra)")
          ->check(IntegerIn(1, 100000))
          ->capture_default_str();
      sub.add_option("--jobs", args->jobs, "Points run at once")->check(IntegerIn(1, 256))->capture_default_str();
      sub.add_flag("--quick", args->quick, "Use the hunt's quick: block and the base's quick form (CI)");
      sub.add_option("--emit-jobs", args->emit_jobs,
                     "Write the next batch's `regolith run` commands to this file (GNU parallel, Slurm: "
                     "OUT/hunt.sbatch) and stop; re-run after they finished to go on");
      sub.add_option("--timeout-s", args->timeout_s, "Wall-time limit per point, overrides the file's timeout_s [s]")
          ->check(IntegerIn(1, 7 * 24 * 3600));
      sub.add_flag("--no-frame-cache", args->no_frame_cache,
                   "Render every point's frames itself (default: points share OUT/frame_cache, so frames two "
                   "points render alike, e.g. a first pass before a lighting change, are rendered once)");
      sub.add_flag("--keep-frame-cache", args->keep_frame_cache, "Keep OUT/frame_cache when the hunt is complete");
      sub.add_option("--max-skipped-frames", args->max_skipped_frames,
                     "More frames without an odometry estimate count as a tracking loss")
          ->check(IntegerIn(0, 1000000))
          ->capture_default_str();
      return [args] {
        if (!args->promote.empty()) {
          if (!args->hunt.empty()) throw std::invalid_argument("--promote takes no HUNT.yaml (got " + args->hunt + ")");
          return Promote(*args);
        }
        if (args->hunt.empty()) throw std::invalid_argument("hunt: HUNT.yaml is required (or --promote OUT/failures/ID)");
        if (args->out.empty()) throw std::invalid_argument("--out is required");
        return Hunt(*args);
      };
    }};

}  // namespace
}  // namespace regolith::tools
