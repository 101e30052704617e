// The hunt's search (issue 34) on synthetic inputs: the sampler (seeded, in range, every 1-D
// projection stratified), the boundary search, the shrinker on a predicate with a known
// minimal form, the boundary estimate on step functions, and the whole driver on a synthetic
// failure region with no process run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "scenarios/hunt_report.h"
#include "scenarios/hunt_run.h"
#include "scenarios/hunt_search.h"

namespace regolith::scenarios {
namespace {

HuntKey Key(const std::string& name, double min, double max, double base,
            HuntKey::Kind kind = HuntKey::Kind::kContinuous) {
  HuntKey k;
  k.key = name;
  k.min = min, k.max = max, k.base = base, k.kind = kind;
  return k;
}

TEST(HuntSampler, LatinHypercubeIsSeededInRangeAndStratifiedInEveryProjection) {
  for (int n : {1, 5, 12, 31}) {
    const auto a = LatinHypercube(n, 4, 7);
    EXPECT_EQ(a, LatinHypercube(n, 4, 7)) << "the same seed gives the same design, n " << n;
    ASSERT_EQ(a.size(), size_t(n));
    if (n > 1) {
      EXPECT_NE(a, LatinHypercube(n, 4, 8)) << "another seed another design, n " << n;
    }
    for (int d = 0; d < 4; ++d) {
      std::set<int> strata;
      for (const auto& p : a) {
        ASSERT_EQ(p.size(), 4u);
        EXPECT_GE(p[size_t(d)], 0.0) << "n " << n << " dim " << d;
        EXPECT_LT(p[size_t(d)], 1.0) << "n " << n << " dim " << d;
        strata.insert(static_cast<int>(std::floor(p[size_t(d)] * n)));
      }
      EXPECT_EQ(strata.size(), size_t(n)) << "every stratum of dim " << d << " holds one of the " << n << " points";
    }
  }
}

TEST(HuntSampler, MaximinKeepsTheMostSpreadOfTheCandidates) {
  auto spread = [](const std::vector<std::vector<double>>& pts) {
    double best = 1e9;
    for (size_t i = 0; i < pts.size(); ++i)
      for (size_t j = i + 1; j < pts.size(); ++j)
        best = std::min(best, std::hypot(pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]));
    return best;
  };
  EXPECT_GE(spread(LatinHypercube(10, 2, 3, 32)), spread(LatinHypercube(10, 2, 3, 1)))
      << "the first candidate is one of the 32";
}

TEST(HuntSampler, UnitCoordinatesMapIntoTheRangesWithWholeNumbersForIntegerKeys) {
  const std::vector<HuntKey> keys = {Key("a", -10, 30, 0), Key("seed", 1, 4, 2, HuntKey::Kind::kCategorical)};
  std::set<double> seeds;
  for (const auto& u : LatinHypercube(40, 2, 11)) {
    const std::vector<double> v = FromUnit(keys, u);
    EXPECT_GE(v[0], -10.0);
    EXPECT_LE(v[0], 30.0);
    EXPECT_EQ(v[1], std::round(v[1])) << "a categorical key takes whole numbers";
    seeds.insert(v[1]);
  }
  EXPECT_EQ(seeds, (std::set<double>{1, 2, 3, 4})) << "40 stratified draws reach every one of 4 values";
  EXPECT_NEAR(ToUnit(keys, {20.0, 1.0})[0], 0.75, 1e-12);
}

TEST(HuntBoundarySearch, BisectsBetweenAFailureAndItsNearestPass) {
  const std::vector<HuntKey> keys = {Key("x", 0, 100, 0)};
  std::vector<SearchSample> samples = {{{10}, false}, {{90}, true}, {{40}, false}};
  auto next = BoundaryCandidates(keys, samples, 4);
  ASSERT_EQ(next.size(), 1u) << "one failure, one pair";
  EXPECT_DOUBLE_EQ(next[0][0], 65.0) << "the midpoint of 90 (failing) and 40 (its nearest pass)";
  // Bisect a step at 57.3 to its resolution: the interval halves every round.
  for (int round = 0; round < 20 && !next.empty(); ++round) {
    samples.push_back({next[0], next[0][0] > 57.3});
    next = BoundaryCandidates(keys, samples, 1);
  }
  double lo = 0, hi = 100;
  for (const auto& s : samples) (s.failed ? hi : lo) = s.failed ? std::min(hi, s.values[0]) : std::max(lo, s.values[0]);
  EXPECT_LE(lo, 57.3);
  EXPECT_GE(hi, 57.3);
  EXPECT_LT(hi - lo, 100.0 / 64 + 1e-9) << "bisected down to the minimum gap, lo " << lo << " hi " << hi;
}

TEST(HuntBoundarySearch, WithoutAnyPassBisectsTowardTheBase) {
  const std::vector<HuntKey> keys = {Key("x", 0, 100, 0)};
  const auto next = BoundaryCandidates(keys, {{{80}, true}}, 2);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_DOUBLE_EQ(next[0][0], 40.0);
}

TEST(HuntShrinker, ReturnsTheKnownMinimalFormOfASyntheticFailure) {
  // Fails iff x0 > 30 and x2 > 0.5: x1 and x3 do not matter; the minimal form from (150, 7,
  // 0.9, 3) is (just above 30, base, just above 0.5, base).
  const std::vector<HuntKey> keys = {Key("x0", 0, 180, 0), Key("x1", -10, 10, 0), Key("x2", 0, 1, 0),
                                     Key("seed", 1, 9, 5, HuntKey::Kind::kCategorical)};
  int calls = 0;
  const auto fails = [&](const std::vector<double>& v) {
    ++calls;
    return v[0] > 30.0 && v[2] > 0.5;
  };
  const ShrinkResult r = Shrink(keys, {150, 7, 0.9, 3}, fails, 12);
  EXPECT_TRUE(fails(r.values)) << "the shrunk point still fails";
  EXPECT_GT(r.values[0], 30.0);
  EXPECT_LT(r.values[0], 30.0 + 150.0 / 4096 + 1e-9) << "12 bisection steps from [0, 150]";
  EXPECT_EQ(r.values[1], 0.0) << "an irrelevant key goes back to its base";
  EXPECT_GT(r.values[2], 0.5);
  EXPECT_LT(r.values[2], 0.5 + 0.9 / 4096 + 1e-9);
  EXPECT_EQ(r.values[3], 5.0) << "the seed is reset to the base's";
  EXPECT_EQ(r.changed, (std::vector<int>{0, 2})) << "the changes that matter";
  EXPECT_EQ(r.evaluations, calls - 1);
}

TEST(HuntShrinker, KeepsACategoricalKeyThatMattersAndBisectsIntegers) {
  const std::vector<HuntKey> keys = {Key("seed", 1, 9, 5, HuntKey::Kind::kCategorical),
                                     Key("n", 0, 64, 0, HuntKey::Kind::kInteger)};
  const ShrinkResult r =
      Shrink(keys, {7, 50}, [](const std::vector<double>& v) { return v[0] == 7 && v[1] >= 13; }, 10);
  EXPECT_EQ(r.values, (std::vector<double>{7, 13})) << "integer bisection lands on the smallest failing value";
}

TEST(HuntBoundaryEstimate, ContainsTheTrueStepOfASyntheticStepFunction) {
  for (double step : {12.5, 77.0, 151.0}) {
    std::vector<std::pair<double, double>> samples;
    for (const auto& u : LatinHypercube(25, 1, 5)) samples.push_back({180 * u[0], 180 * u[0] < step ? 1.0 : 0.2});
    const BoundaryEstimate e = EstimateBoundary(samples);
    ASSERT_EQ(e.status, BoundaryEstimate::Status::kFound) << "step " << step;
    EXPECT_TRUE(e.falls_with_value);
    EXPECT_LE(e.lo, step) << "step " << step;
    EXPECT_GE(e.hi, step) << "step " << step;
    EXPECT_LE(e.hi - e.lo, 2 * 180.0 / 25) << "neighbouring samples of a 25-point design, step " << step;
    EXPECT_EQ(e.misclassified, 0);
  }
}

TEST(HuntBoundaryEstimate, FallingTowardSmallValuesNoisyLabelsAndNoCrossing) {
  std::vector<std::pair<double, double>> rising = {{1, 0.0}, {2, 0.3}, {3, 0.9}, {4, 1.0}, {5, 0.1}, {6, 1.0}, {7, 1.0}};
  const BoundaryEstimate e = EstimateBoundary(rising);
  ASSERT_EQ(e.status, BoundaryEstimate::Status::kFound);
  EXPECT_FALSE(e.falls_with_value) << "recall drops as the value shrinks";
  EXPECT_EQ(e.misclassified, 1) << "the one sample at 5 is on the wrong side";
  EXPECT_EQ(e.lo, 2.0);
  EXPECT_EQ(e.hi, 3.0);
  EXPECT_EQ(EstimateBoundary({{1, 1.0}, {2, 0.5}}).status, BoundaryEstimate::Status::kNotReached);
  EXPECT_EQ(EstimateBoundary({{1, 0.0}, {2, 0.4}}).status, BoundaryEstimate::Status::kAlwaysBelow);
  EXPECT_EQ(EstimateBoundary({}).status, BoundaryEstimate::Status::kNoData);
  EXPECT_EQ(EstimateBoundary({{3, 0.0}, {3, 1.0}}).status, BoundaryEstimate::Status::kNoData);
}

TEST(HuntDriver, FindsBisectsAndShrinksASyntheticFailureRegion) {
  // Misses a loop iff the sun change exceeds 100 deg; the elevation does not matter.
  HuntSpec spec;
  spec.strategies = {"kf"};
  spec.fail_on = {FailureKind::kMissedLoop};
  spec.keys = {Key("lighting.revisit.sun_azimuth_delta_deg", 0, 180, 0), Key("elevation", 10, 60, 35)};
  spec.shrink_steps = 6;
  spec.shrink_max_failures = 2;
  int runs = 0;
  const HuntEvaluator evaluate = [&](const std::vector<HuntPoint>& batch) {
    std::vector<PointVerdict> out;
    for (const HuntPoint& p : batch) {
      ++runs;
      PointVerdict v;
      StrategyOutcome o;
      o.strategy = "kf";
      o.should_match = 2;
      o.recalled = p.values[0] > 100 ? 0 : 2;
      o.recall = o.recalled / 2.0;
      if (o.recalled < 2) o.missed.push_back("q3-m0, kf rejected: synthetic");
      v.strategies.push_back(o);
      if (!o.missed.empty()) v.failures.push_back({"kf", FailureKind::kMissedLoop});
      out.push_back(v);
    }
    return out;
  };
  HuntOptions options;
  options.budget = 12;
  options.batch = 2;
  const HuntResult r = RunHunt(spec, options, evaluate);
  EXPECT_EQ(r.points.size(), size_t(runs)) << "every evaluated point is recorded";
  int sampled = 0;
  for (const HuntPoint& p : r.points) sampled += p.phase != "shrink" ? 1 : 0;
  EXPECT_EQ(sampled, 12) << "the budget is spent on design and boundary points";
  EXPECT_EQ(r.points.front().name, "d000");
  ASSERT_FALSE(r.failures.empty()) << "a 12-point design over [0, 180] samples the failing 80 deg";
  const ShrunkFailure& f = r.failures.front();
  EXPECT_EQ(f.kind, FailureKind::kMissedLoop);
  EXPECT_EQ(f.changed, (std::vector<int>{0})) << "only the sun change matters";
  EXPECT_EQ(f.values[1], 35.0) << "the elevation goes back to the base";
  EXPECT_GT(f.values[0], 100.0);
  EXPECT_LT(f.values[0], 100.0 + 180.0 / 64) << "six bisection steps from at most 180";
  const std::vector<HuntPoint> again = RunHunt(spec, options, evaluate).points;
  ASSERT_EQ(again.size(), r.points.size()) << "the same spec and verdicts give the same points (resume)";
  for (size_t i = 0; i < again.size(); ++i) EXPECT_EQ(again[i].values, r.points[i].values) << again[i].name;
}

TEST(HuntBoundaries, OrderedKeysGetARowPerStrategyACategoricalKeyNone) {
  HuntSpec spec;
  spec.strategies = {"3d", "kf"};
  spec.keys = {Key("lighting.revisit.sun_azimuth_delta_deg", 0, 180, 0),
               Key("terrain.seed", 1, 1000, 21, HuntKey::Kind::kCategorical),
               Key("path.segments[1].revisit.lateral_offset_m", 0, 2, 0, HuntKey::Kind::kInteger)};
  HuntResult result;
  for (int i = 0; i < 6; ++i) {
    HuntPoint p;
    p.name = "d00" + std::to_string(i);
    p.values = {30.0 * i, 100.0 + i, double(i % 3)};
    PointVerdict v;
    for (const char* s : {"3d", "kf"}) {
      StrategyOutcome o;
      o.strategy = s;
      o.should_match = 1;
      o.recalled = p.values[0] < 90 ? 1 : 0;
      o.recall = o.recalled;
      v.strategies.push_back(o);
    }
    result.points.push_back(p);
    result.verdicts.push_back(v);
  }
  const std::vector<BoundaryRow> rows = HuntBoundaries(spec, result);
  ASSERT_EQ(rows.size(), 4u) << "two ordered keys times two strategies; the seed has no boundary";
  for (const BoundaryRow& r : rows) EXPECT_NE(r.key, "terrain.seed");
  EXPECT_EQ(rows[0].key, "lighting.revisit.sun_azimuth_delta_deg");
  EXPECT_EQ(rows[0].strategy, "3d");
  EXPECT_EQ(rows[0].estimate.samples, 6);
  EXPECT_GE(rows[0].estimate.value, 60.0);
  EXPECT_LE(rows[0].estimate.value, 90.0) << "recall falls between the samples at 60 and 90 deg";
}

}  // namespace
}  // namespace regolith::scenarios
