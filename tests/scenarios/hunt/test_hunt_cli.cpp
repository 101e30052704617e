// Issue 34 end to end through the CLI: a short quick hunt (budget 2) finds a KF failure, shrinks
// it, and writes failures/<id>/scenario.yaml that `regolith run` alone exits 2 on; a re-run
// resumes without running anything; --emit-jobs hands out only the points not yet run; the
// points are given the hunt's frame cache.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "tests/scenarios/cli_shell.h"

namespace {

namespace fs = std::filesystem;

using Result = regolith::testing::ShellResult;
using regolith::testing::ReadFile;
using regolith::testing::Shell;

std::string Cli() { return REGOLITH_CLI; }
std::string Data(const std::string& name) { return std::string(REGOLITH_SOURCE_DIR) + "/tests/scenarios/data/" + name; }

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("regolith_hunt_cli_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(HuntCli, ShortQuickHuntShrinksAFailureThatRegolithRunReproducesWithExit2) {
  const fs::path out = Fresh("tiny");
  const std::string hunt = Cli() + " hunt " + Data("tiny_hunt.yaml") + " --quick --budget 2 --jobs 2 --out " + out.string();
  const Result r = Shell("timeout 1500 " + hunt);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path failure = out / "failures" / "f01";
  ASSERT_TRUE(fs::exists(failure / "scenario.yaml")) << r.output;
  const std::string yaml = ReadFile(failure / "scenario.yaml");
  EXPECT_NE(yaml.find("# fails: kf: missed q"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("path.revisit.heading_delta_deg: 0 -> "), std::string::npos)
      << "the heading change is the change that matters\n" << yaml;
  EXPECT_NE(yaml.find("loop_recall_min: 1"), std::string::npos) << "the expect: block states the failure\n" << yaml;
  EXPECT_TRUE(fs::exists(failure / "report.json")) << "the shrunk run's report is kept";
  EXPECT_TRUE(fs::exists(failure / "failures" / "index.md")) << "and its failures/ evidence";
  const std::string md = ReadFile(out / "hunt.md");
  EXPECT_NE(md.find("| `path.revisit.heading_delta_deg` | kf |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "boundary.csv"));
  EXPECT_TRUE(fs::exists(out / "boundary_heading_delta_deg.png")) << "tools/plot_hunt.py drew the boundary";
  // The points ran with OUT/frame_cache (a heading hunt's points share no frame: docs/speed.md),
  // which is removed once the hunt is complete.
  int with_cache = 0;
  for (const auto& point : fs::directory_iterator(out / "points"))
    with_cache += ReadFile(point.path() / "log.txt").find("frame cache " + (out / "frame_cache").string()) != std::string::npos;
  EXPECT_GT(with_cache, 0) << "the points are given the hunt's frame cache";
  EXPECT_FALSE(fs::exists(out / "frame_cache")) << "removed once the hunt is complete";

  const Result replay = Shell("timeout 1200 " + Cli() + " run " + (failure / "scenario.yaml").string() + " --out " +
                              (out / "replay").string());
  EXPECT_EQ(replay.exit_code, 2) << "regolith run on the shrunk failure alone misses its expect:\n" << replay.output;
  EXPECT_NE(replay.output.find("expect missed: kf.loop_recall_min"), std::string::npos) << replay.output;

  const Result again = Shell("timeout 1500 " + hunt);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("running"), std::string::npos) << "a re-run resumes: nothing runs again\n" << again.output;
  EXPECT_EQ(ReadFile(out / "hunt.md"), md) << "and gives the same hunt";

  const fs::path emitted = Fresh("emit");
  const Result emit = Shell(Cli() + " hunt " + Data("tiny_hunt.yaml") + " --quick --budget 2 --out " +
                            emitted.string() + " --emit-jobs " + (emitted / "jobs.txt").string());
  ASSERT_EQ(emit.exit_code, 0) << emit.output;
  EXPECT_NE(emit.output.find("1 jobs of the next batch"), std::string::npos)
      << "the design of a budget of 2 is one point (design share 0.6)\n" << emit.output;
  EXPECT_NE(ReadFile(emitted / "jobs.txt").find(" run "), std::string::npos);
  EXPECT_TRUE(fs::exists(emitted / "hunt.sbatch"));
}

}  // namespace
