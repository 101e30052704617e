// Issue 8 end to end: `--matching kf` on the quick lab dataset (the loop driven again in the same
// direction, 0.2 m to the left, under the same sun) against the exact ground truth of the
// submap origins.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "tests/scenarios/scenario_fixture.h"

namespace regolith::scenarios::testing {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(ScenarioMatchKf, QuickLabSameDirectionRevisitAcceptsLoopsAndNoneIsWrong) {
  SlamSettings settings;
  settings.pipeline.matching = slam::MatchingStrategy::kKf;
  const SimulatedRun& run = GetRun("scenarios/lab.yaml", /*quick=*/true, "lab_quick_kf", settings);
  int accepted = 0;
  std::map<std::string, int> reasons;
  for (const auto& c : run.slam.pipeline->constraints()) {
    ASSERT_EQ(c.modality, "kf");
    if (!c.accepted) {
      ++reasons[c.reason];
      continue;
    }
    ++accepted;
    const LoopError e = ErrorAgainstTruth(run, c.query_id, c.match_id, c.T_query_match);
    std::printf("[ measured ] kf accepted %ld-%ld: error %.3f m, %.2f deg\n", static_cast<long>(c.query_id),
                static_cast<long>(c.match_id), e.trans_m, e.rot_rad / kDeg);
    EXPECT_LT(e.trans_m, 0.3) << "loop " << c.query_id << "-" << c.match_id;
    EXPECT_LT(e.rot_rad, 3.0 * kDeg) << "loop " << c.query_id << "-" << c.match_id;
    EXPECT_EQ(c.cov.llt().info(), Eigen::Success) << "loop " << c.query_id << "-" << c.match_id;
  }
  for (const auto& [reason, n] : reasons) std::printf("[ measured ] kf rejected %s: %d\n", reason.c_str(), n);
  EXPECT_GE(accepted, 1) << "the same-direction revisit closes at least one loop by keyframes";
}

}  // namespace
}  // namespace regolith::scenarios::testing
