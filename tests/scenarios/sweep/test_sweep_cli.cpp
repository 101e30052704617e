// Issue 10 end to end through the CLI: a three-point quick sun sweep closes loops with
// precision 1 and valid recall values; two emitted jobs run by GNU parallel and `regolith
// aggregate` give byte for byte the sweep.csv of `regolith sweep`; a re-run resumes; a sweep
// killed at random moments leaves complete or absent reports and resumes to the same results.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <signal.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/scenarios/cli_shell.h"

namespace {

namespace fs = std::filesystem;

using Result = regolith::testing::ShellResult;
using regolith::testing::ReadFile;
using regolith::testing::Shell;

std::string Cli() { return REGOLITH_CLI; }
std::string Data(const std::string& name) { return std::string(REGOLITH_SOURCE_DIR) + "/tests/scenarios/data/" + name; }

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("regolith_sweep_cli_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

/// sweep.csv as rows of column name -> value.
std::vector<std::map<std::string, std::string>> ReadCsv(const fs::path& path) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream ls(line);
    std::string cell;
    for (size_t i = 0; i < header.size(); ++i) {
      if (!std::getline(ls, cell, ',')) cell.clear();
      row[header[i]] = cell;
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(SweepCli, QuickSunSweepOfThreePointsClosesLoopsWithPrecisionOne) {
  const fs::path out = Fresh("sun");
  const Result r = Shell("timeout 840 " + Cli() + " sweep " + Data("sun_sweep_ci.yaml") + " --quick --jobs 2 --out " +
                         out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = ReadCsv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 12u) << "3 points x 4 strategies";
  int recalled_at_zero = 0;
  for (const auto& row : rows) {
    SCOPED_TRACE(row.at("point") + " " + row.at("strategy"));
    EXPECT_EQ(row.at("status"), "ok");
    EXPECT_GT(std::stoi(row.at("should_match")), 0) << "every point revisits its traverse";
    const double recall = std::stod(row.at("loop_recall"));
    EXPECT_GE(recall, 0.0);
    EXPECT_LE(recall, 1.0);
    if (row.at("strategy") == "none") continue;
    EXPECT_EQ(row.at("false_constraints"), "0");
    if (!row.at("loop_precision").empty()) {
      EXPECT_EQ(row.at("loop_precision"), "1.0000");
    }
    if (row.at("lighting.revisit.sun_azimuth_delta_deg") == "0") recalled_at_zero += recall > 0 ? 1 : 0;
  }
  EXPECT_GE(recalled_at_zero, 2) << "under the same sun at least two modalities close a loop";
  EXPECT_TRUE(fs::exists(out / "recall_vs_sun_azimuth_delta_deg.png"));
  EXPECT_TRUE(fs::exists(out / "failures" / "failures.md"));
  EXPECT_NE(ReadFile(out / "sweep.md").find("3 points: 3 complete"), std::string::npos);
}

TEST(SweepCli, EmittedJobsThroughGnuParallelAggregateToTheSweepsCsv) {
  const fs::path a = Fresh("inproc"), b = Fresh("parallel");
  const std::string sweep = Data("tiny_sweep.yaml");
  const Result in_process = Shell("timeout 600 " + Cli() + " sweep " + sweep + " --jobs 2 --out " + a.string());
  ASSERT_EQ(in_process.exit_code, 0) << in_process.output;
  const fs::path jobs = b / "jobs.txt";
  fs::create_directories(b);
  const Result emit = Shell(Cli() + " sweep " + sweep + " --out " + b.string() + " --emit-jobs " + jobs.string());
  ASSERT_EQ(emit.exit_code, 0) << emit.output;
  std::istringstream lines(ReadFile(jobs));
  int n = 0;
  for (std::string l; std::getline(lines, l);) n += l.find(" run ") != std::string::npos ? 1 : 0;
  EXPECT_EQ(n, 2) << ReadFile(jobs);
  EXPECT_NE(ReadFile(b / "sweep.sbatch").find("#SBATCH --array=1-2"), std::string::npos);
  const Result par = Shell("timeout 600 parallel --jobs 2 < " + jobs.string());
  ASSERT_EQ(par.exit_code, 0) << par.output;
  const Result agg = Shell(Cli() + " aggregate " + b.string());
  ASSERT_EQ(agg.exit_code, 0) << agg.output;
  const std::string csv = ReadFile(a / "sweep.csv");
  EXPECT_EQ(ReadCsv(a / "sweep.csv").size(), 8u) << csv;
  EXPECT_EQ(ReadFile(b / "sweep.csv"), csv) << "other processes, same points: the same bytes";
  // Re-running the sweep resumes: nothing runs again and the table is unchanged.
  const Result again = Shell("timeout 600 " + Cli() + " sweep " + sweep + " --jobs 2 --out " + a.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("2/2 done (2 skipped as complete)"), std::string::npos) << again.output;
  EXPECT_EQ(ReadFile(a / "sweep.csv"), csv);
}


/// report.json without what may differ between two runs of the same point (timings, version, and the
/// paths of the point's folder).
nlohmann::json ComparableReport(const fs::path& folder) {
  nlohmann::json j = nlohmann::json::parse(ReadFile(folder / "report.json"));
  j.erase("timings");
  j.erase("version");
  j["scenario"].erase("file");  // the point's own folder, which differs between the two sweeps
  j["scenario"].erase("yaml");  // names that folder too; the values in effect are in sweep.csv's point
  for (auto& [name, strategy] : j["strategies"].items()) strategy.erase("timings");
  return j;
}

TEST(SweepCli, PointsSharingTheirFirstPassThroughTheFrameCacheGiveTheReportsOfIndependentRuns) {
  const fs::path cached = Fresh("cached"), independent = Fresh("independent");
  const std::string sweep = Data("tiny_sweep.yaml");
  // One point after the other: the second reads the first pass the first one stored.
  const Result a = Shell("timeout 600 " + Cli() + " sweep " + sweep + " --jobs 1 --keep-frame-cache --out " +
                         cached.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Result b = Shell("timeout 600 " + Cli() + " sweep " + sweep + " --jobs 2 --no-frame-cache --out " +
                         independent.string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_TRUE(fs::is_directory(cached / "frame_cache"));
  EXPECT_FALSE(fs::exists(independent / "frame_cache"));
  EXPECT_EQ(ReadFile(cached / "sweep.csv"), ReadFile(independent / "sweep.csv"));
  int points = 0, hits = 0;
  for (const auto& entry : fs::directory_iterator(cached / "points")) {
    const fs::path twin = independent / "points" / entry.path().filename();
    SCOPED_TRACE(entry.path().filename().string());
    ASSERT_TRUE(fs::exists(twin / "report.json"));
    EXPECT_EQ(ComparableReport(entry.path()), ComparableReport(twin)) << "the frame cache changed a result";
    const nlohmann::json t = nlohmann::json::parse(ReadFile(entry.path() / "report.json"))["timings"];
    hits += t.at("frame_cache_hits").get<int>();
    EXPECT_EQ(nlohmann::json::parse(ReadFile(twin / "report.json"))["timings"].at("frame_cache_hits").get<int>(), 0);
    ++points;
  }
  EXPECT_EQ(points, 2);
  EXPECT_GT(hits, 0) << "the second point shares the first pass of the first";
}

/// Every process whose command line names `dir` (a point of that sweep still running).
std::vector<std::string> ProcessesNaming(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid == std::to_string(getpid())) continue;
    std::string cmdline = ReadFile(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(dir.string()) != std::string::npos) found.push_back(pid + ": " + cmdline);
  }
  return found;
}

/// Starts `regolith sweep` as its own session (so that killing it is what a scheduler does).
pid_t StartSweep(const std::string& sweep, const fs::path& out) {
  const std::string log = (out.string() + ".log");
  const pid_t pid = fork();
  if (pid == 0) {
    setsid();
    const std::string command = "exec " + Cli() + " sweep " + sweep + " --jobs 2 --out " + out.string() + " >>" +
                                log + " 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/// Issue 35, "complete or absent": kills `regolith sweep` at seeded random moments, alternately
/// with SIGKILL (nothing runs after it: no handler, the points are only tied to the sweep by
/// PR_SET_PDEATHSIG) and SIGTERM (the sweep stops its points). After each kill no point process
/// is left, and every point folder holds a complete report (report.json parses with its
/// strategies, report.md beside it) or no report.json. The re-run then redoes exactly the points
/// without one, and every point's report equals that of an uninterrupted sweep.
TEST(SweepCli, ASweepKilledAtRandomMomentsLeavesCompleteOrAbsentReportsAndRedoesOnlyTheKilledPoints) {
  const fs::path reference = Fresh("kill_reference"), killed = Fresh("kill_killed");
  const std::string sweep = Data("tiny_sweep.yaml");
  const auto t0 = std::chrono::steady_clock::now();
  const Result whole = Shell("timeout 600 " + Cli() + " sweep " + sweep + " --jobs 2 --no-frame-cache --out " +
                             reference.string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const double sweep_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::mt19937 rng(35);
  std::uniform_real_distribution<double> moment(0.02, 0.9);
  int complete = 0, kills = 0;
  for (int k = 0; k < 6 && complete < 2; ++k) {
    const pid_t pid = StartSweep(sweep, killed);
    ASSERT_GT(pid, 0);
    const double at_s = moment(rng) * sweep_s;
    std::this_thread::sleep_for(std::chrono::duration<double>(at_s));
    const int sig = k % 2 == 0 ? SIGKILL : SIGTERM;
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    ++kills;
    SCOPED_TRACE("kill " + std::to_string(k) + " (signal " + std::to_string(sig) + ") at " + std::to_string(at_s) + " s");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a point that outlived the sweep would show now
    const std::vector<std::string> left = ProcessesNaming(killed);
    EXPECT_TRUE(left.empty()) << left.size() << " processes outlived the sweep, the first: " << left.front();
    complete = 0;
    if (!fs::exists(killed / "points")) continue;
    for (const auto& point : fs::directory_iterator(killed / "points")) {
      const fs::path report = point.path() / "report.json";
      if (!fs::exists(report)) continue;
      const nlohmann::json j = nlohmann::json::parse(ReadFile(report), nullptr, /*allow_exceptions=*/false);
      EXPECT_FALSE(j.is_discarded()) << report << " is there but does not parse: a half-written report";
      EXPECT_TRUE(!j.is_discarded() && j.contains("strategies")) << report;
      complete += fs::exists(point.path() / "report.md") ? 1 : 0;
    }
  }
  EXPECT_GE(kills, 2);
  const Result resumed = Shell("timeout 600 " + Cli() + " sweep " + sweep + " --jobs 2 --out " + killed.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("2/2 done (" + std::to_string(complete) + " skipped as complete)"), std::string::npos)
      << "the re-run redoes exactly the " << 2 - complete << " points without a complete report:\n"
      << resumed.output;
  int points = 0;
  for (const auto& entry : fs::directory_iterator(reference / "points")) {
    SCOPED_TRACE(entry.path().filename().string());
    const fs::path twin = killed / "points" / entry.path().filename();
    ASSERT_TRUE(fs::exists(twin / "report.json"));
    EXPECT_EQ(ComparableReport(entry.path()), ComparableReport(twin)) << "a killed and resumed point differs";
    ++points;
  }
  EXPECT_EQ(points, 2);
  EXPECT_EQ(ReadFile(killed / "sweep.csv"), ReadFile(reference / "sweep.csv"));
}

}  // namespace
