// Issue 14: the revisit truth (frame_overlap.csv) of the quick etna scenario lists pairs only
// where the path truly returns (cameras within twice the near range) - and does list the
// revisits. The images are rendered at half the quick rig's size: the truth is geometric (exact
// depth and poses), only the cost of rendering 883 frames changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"

namespace regolith::scenarios {
namespace {

struct OverlapRow {
  int i, j;
  double t_i_s, t_j_s, overlap, distance_m, heading_deg;
};

std::vector<OverlapRow> ReadOverlap(const std::string& path) {
  std::ifstream in(path);
  std::vector<OverlapRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    for (char& c : line) c = c == ',' ? ' ' : c;
    std::istringstream fields(line);
    OverlapRow r{};
    long long ti = 0, tj = 0;
    fields >> r.i >> r.j >> ti >> tj >> r.overlap >> r.distance_m >> r.heading_deg;
    EXPECT_FALSE(fields.fail()) << path << ": " << line;
    r.t_i_s = ti * 1e-9;
    r.t_j_s = tj * 1e-9;
    rows.push_back(r);
  }
  return rows;
}

TEST(RevisitTruth, QuickEtnaPairsOnlyWhereThePathReturns) {
  Scenario s = LoadScenario(std::string(REGOLITH_SOURCE_DIR) + "/scenarios/etna.yaml", {/*quick=*/true});
  s.rig.width /= 2;
  s.rig.height /= 2;
  s.rig.fx /= 2;
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("regolith_revisit_truth_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  SimulateOptions options;
  options.write_kitti = false;
  options.write_depth = false;
  const SimulateResult r = SimulateToDataset(s, dir, options);
  const std::vector<OverlapRow> rows = ReadOverlap(dir + "/frame_overlap.csv");
  ASSERT_EQ(static_cast<int>(rows.size()), r.overlap_pairs);
  ASSERT_GT(rows.size(), 0u) << "quick etna revisits its middle traverse and crosses its loops";
  const double near = options.overlap.near_range_m;
  double longest_gap_s = 0.0;
  for (const OverlapRow& row : rows) {
    EXPECT_LE(row.distance_m, 2.0 * near) << "frames " << row.i << "," << row.j;
    EXPECT_GT(std::abs(row.t_j_s - row.t_i_s), options.overlap.min_separation_s);
    EXPECT_GE(row.heading_deg, 0.0);
    EXPECT_LE(row.heading_deg, 180.0);
    longest_gap_s = std::max(longest_gap_s, std::abs(row.t_j_s - row.t_i_s));
  }
  std::cout << "[ measured ] quick etna: " << rows.size() << " revisit pairs of " << r.frames
            << " frames, longest gap " << longest_gap_s << " s\n";
  EXPECT_GT(longest_gap_s, 60.0) << "the same-direction revisit comes a minute or more after the first visit";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regolith::scenarios
