// Issue 8, §IV-B steps 1–2 on hand-made score sequences.
#include <gtest/gtest.h>

#include "slam/loop/matchkf/bow_selection.h"

namespace regolith::slam {
namespace {

TEST(BowWindow, KeepsTheBestOnlyIfItsNeighboursExceedSixtyPercentOfIt) {
  struct Case {
    std::vector<double> scores;
    int best;
    bool accepted;
  };
  const std::vector<Case> cases{
      {{0.1, 0.6, 0.9, 0.6, 0.1}, 2, true},    // 0.6 > 0.54 on both sides
      {{0.1, 0.5, 0.9, 0.6, 0.1}, 2, false},   // 0.5 < 0.54 on the left
      {{0.1, 0.9, 0.1}, 1, false},             // an isolated peak
      {{0.9, 0.7, 0.1}, 0, true},              // at the start: its one neighbour counts
      {{0.2, 0.3, 0.55, 0.9}, 3, true},        // at the end: 0.55 > 0.54
      {{0.4}, 0, true},                        // a single keyframe has no neighbours
      {{0.0, 0.0}, 0, false},                  // nothing in common
  };
  for (const Case& c : cases) {
    const WindowSelection s = SelectByWindow(c.scores, 3, 0.6);
    EXPECT_EQ(s.best, c.best) << ::testing::PrintToString(c.scores);
    EXPECT_EQ(s.accepted, c.accepted) << ::testing::PrintToString(c.scores);
    EXPECT_EQ(s.score, c.scores[static_cast<size_t>(c.best)]);
  }
  EXPECT_FALSE(SelectByWindow({0.6, 0.9, 0.6, 0.1, 0.9}, 3, 0.6).best == 4) << "ties keep the first";
  EXPECT_FALSE(SelectByWindow({0.25, 0.5}, 3, 0.5).accepted) << "exactly the ratio is not above it";
  EXPECT_FALSE(SelectByWindow({0.3, 0.6, 0.9, 0.6, 0.1}, 5, 0.6).accepted) << "a window of 5 sees 0.3";
}

TEST(BowGlobalThreshold, AcceptsAboveSixtyPercentOfTheRangeSoFar) {
  GlobalScoreThreshold t(0.6);
  const std::vector<std::pair<double, bool>> sequence{
      {0.30, false},  // the first evaluation: no range yet
      {0.50, true},   // range [0.3, 0.5] -> threshold 0.42
      {0.40, false},  // 0.40 < 0.42
      {0.10, false},  // range [0.1, 0.5] -> 0.34
      {0.45, true},   // 0.45 > 0.34
      {0.90, true},   // a new maximum always passes: 0.9 > 0.58
      {0.50, false},  // range [0.1, 0.9] -> 0.58
      {0.59, true},
  };
  for (size_t i = 0; i < sequence.size(); ++i)
    EXPECT_EQ(t.Evaluate(sequence[i].first), sequence[i].second) << "evaluation " << i << " s = " << sequence[i].first;
  EXPECT_EQ(t.count(), 8);
  EXPECT_DOUBLE_EQ(t.s_min(), 0.1);
  EXPECT_DOUBLE_EQ(t.s_max(), 0.9);
}

}  // namespace
}  // namespace regolith::slam
