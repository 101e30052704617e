// Pose-graph update time with 100 and 1000 submaps (issue 4 target: ≤ 50 ms per update at 1000).
//
// The graph: laps of a 70 m square with 10 submaps a side (40 per lap), drifting odometry and
// a correct loop every 10 submaps to the first lap, optimized once. One "update" is what the
// pipeline does per accepted loop: add the constraint and re-optimize warm-started.
// Baseline (same run, same graph): one pass computing every edge's residual and chi² — the
// printed ratio says how many such passes one update costs. Also: the first loop closure on a
// purely odometric graph (a large correction), and the relative covariances for the
// candidate queue (newest submap against every older one).
#include "slam/backend/pose_graph.h"

#include "tests/slam/backend/synthetic_graph.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

namespace regolith::slam {
namespace {

constexpr int kPerSide = 10;
constexpr double kSide = 70.0;      // [m], submaps 7 m apart as in the paper
constexpr double kYawSigma = 0.01;  // [rad/step]

struct Fixture {
  testing::SquareLaps laps;
  std::unique_ptr<PoseGraph> graph;
  int next_loop = 0;
};

Eigen::Isometry3d TrueRelative(const testing::SquareLaps& laps, int a, int b) {
  return laps.T_world_gt[a].inverse() * laps.T_world_gt[b];
}

std::unique_ptr<Fixture> MakeFixture(int n, bool with_loops) {
  auto f = std::make_unique<Fixture>();
  f->laps = testing::MakeSquareLaps(n, kPerSide, kSide, kYawSigma, /*seed=*/77);
  f->graph = std::make_unique<PoseGraph>();
  testing::FillGraph(f->laps, f->graph.get());
  const int lap = f->laps.nodes_per_lap;
  if (with_loops) {
    for (int i = lap; i < n; i += 10)
      f->graph->AddEdge(i, i % lap, EdgeKind::kLoopSubmap, TrueRelative(f->laps, i, i % lap),
                        testing::LoopCovariance());
    f->graph->Optimize();
  }
  return f;
}

void BM_ResidualPass(benchmark::State& state) {  // the baseline
  auto f = MakeFixture(state.range(0), true);
  for (auto _ : state) {
    double chi2 = 0.0;
    for (const EdgeInfo& e : f->graph->Edges()) chi2 += f->graph->Residual(e.id).chi2;
    benchmark::DoNotOptimize(chi2);
  }
}

void BM_UpdateAfterLoop(benchmark::State& state) {
  const int n = state.range(0);
  auto f = MakeFixture(n, true);
  const int lap = f->laps.nodes_per_lap;
  int iterations = 0;
  for (auto _ : state) {
    // A new correct loop from the newest lap to an earlier pass at the same place.
    const int from = n - 1 - (f->next_loop++ * 7) % (lap - 1);
    const int to = from % lap;
    f->graph->AddEdge(from, to, EdgeKind::kLoopSubmap, TrueRelative(f->laps, from, to), testing::LoopCovariance());
    iterations += f->graph->Optimize().iterations;
  }
  state.counters["lm_iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

void BM_FirstLoopClosure(benchmark::State& state) {
  const int n = state.range(0);
  int iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto f = MakeFixture(n, false);
    f->graph->Optimize();
    state.ResumeTiming();
    f->graph->AddEdge(n - 1, (n - 1) % f->laps.nodes_per_lap, EdgeKind::kLoopSubmap,
                      TrueRelative(f->laps, n - 1, (n - 1) % f->laps.nodes_per_lap), testing::LoopCovariance());
    iterations += f->graph->Optimize().iterations;
  }
  state.counters["lm_iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

void BM_RelativeCovariancesNewestToAll(benchmark::State& state) {
  const int n = state.range(0);
  auto f = MakeFixture(n, true);
  std::vector<int64_t> ids;
  for (int i = 0; i < n - 2; ++i) ids.push_back(i);
  for (auto _ : state) benchmark::DoNotOptimize(f->graph->ComputeRelativeCovariances(n - 1, ids).ok);
}

// What the pipeline does per finished submap: covariances only to the submaps within reach
// (CandidateQueue::PossibleMatches), here the 10 nearest older ones in id.
void BM_RelativeCovariancesTenNearby(benchmark::State& state) {
  const int n = state.range(0);
  auto f = MakeFixture(n, true);
  std::vector<int64_t> ids;
  for (int i = n - 12; i < n - 2; ++i) ids.push_back(i);
  for (auto _ : state) benchmark::DoNotOptimize(f->graph->ComputeRelativeCovariances(n - 1, ids).ok);
}

// What the pipeline asks for when one submap closes (BackEnd::QueueCandidates): the relative
// covariances of the newest submap to the older ones within reach (CandidateQueue::PossibleMatches),
// on a lawn-mower survey (rows of 10 submaps 7 m apart, rows 8 m apart, alternating direction)
// with a few loops: at 1/4, 1/2 and 3/4 of the run and one between the two previous rows, so
// that some candidates lie across a loop (local marginal) and some only behind the chain.
struct SurveyFixture {
  testing::SquareLaps drive;
  std::unique_ptr<PoseGraph> graph;
  std::vector<int64_t> ids;
  double max_relative_error = 0.0;  ///< ‖Σ − Σ_ceres‖/‖Σ_ceres‖ over the ids
};

Eigen::Isometry3d SurveyPose(int i) {
  const int row = i / 10, col = i % 10;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(row % 2 == 0 ? 7.0 * col : 63.0 - 7.0 * col, 8.0 * row, 0.0);
  if (row % 2 == 1) T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

int SameSpotPreviousRow(int i) { return (i / 10 - 1) * 10 + 9 - i % 10; }

std::unique_ptr<SurveyFixture> MakeSurvey(int n) {
  auto f = std::make_unique<SurveyFixture>();
  std::vector<Eigen::Isometry3d> gt;
  for (int i = 0; i < n; ++i) gt.push_back(SurveyPose(i));
  f->drive = testing::MakeDrive(std::move(gt), kYawSigma, /*seed=*/78);
  f->graph = std::make_unique<PoseGraph>();
  testing::FillGraph(f->drive, f->graph.get());
  for (int from : {n / 4, n / 2, 3 * n / 4, n - 13}) {
    const int to = SameSpotPreviousRow(from);
    f->graph->AddEdge(from, to, EdgeKind::kLoopSubmap, TrueRelative(f->drive, from, to), testing::LoopCovariance());
  }
  f->graph->Optimize();
  const double reach = 15.0;  // 2 × submap radius + r₀ + r_max [m]
  for (int i = 0; i + 2 < n; ++i)
    if ((SurveyPose(i).translation() - SurveyPose(n - 1).translation()).norm() <= reach) f->ids.push_back(i);
  const RelativeCovariances fast = f->graph->ComputeRelativeCovariances(n - 1, f->ids);
  const RelativeCovariances full = f->graph->ComputeRelativeCovariancesCeres(n - 1, f->ids);
  for (int64_t id : f->ids) {
    const Matrix6d& b = full.T_ref_node.at(id).cov;
    f->max_relative_error = std::max(f->max_relative_error, (fast.T_ref_node.at(id).cov - b).norm() / b.norm());
  }
  return f;
}

void BM_CandidateCovariances(benchmark::State& state) {
  auto f = MakeSurvey(state.range(0));
  const int64_t ref = state.range(0) - 1;
  for (auto _ : state) benchmark::DoNotOptimize(f->graph->ComputeRelativeCovariances(ref, f->ids).ok);
  state.counters["ids"] = static_cast<double>(f->ids.size());
  state.counters["max_rel_err_vs_ceres"] = f->max_relative_error;
}

// The same queries through ceres::Covariance over the whole graph: the O(graph) baseline.
void BM_CandidateCovariancesCeres(benchmark::State& state) {
  auto f = MakeSurvey(state.range(0));
  const int64_t ref = state.range(0) - 1;
  for (auto _ : state) benchmark::DoNotOptimize(f->graph->ComputeRelativeCovariancesCeres(ref, f->ids).ok);
  state.counters["ids"] = static_cast<double>(f->ids.size());
}

BENCHMARK(BM_CandidateCovariances)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_CandidateCovariancesCeres)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_ResidualPass)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_UpdateAfterLoop)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_FirstLoopClosure)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(5)->MeasureProcessCPUTime();
BENCHMARK(BM_RelativeCovariancesNewestToAll)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_RelativeCovariancesTenNearby)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// Collects real times so that ratios against the baseline can be printed after the table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {  // in the run's unit (ms)
      ms_[r.benchmark_name()] = r.GetAdjustedRealTime();
      cpu_ms_[r.benchmark_name()] = r.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void PrintRatios() const {
    std::printf("\nratios (same run):\n");
    for (const char* n : {"100", "1000"}) {
      const std::string suffix = std::string("/") + n;
      const double base = Get("BM_ResidualPass" + suffix);
      for (const char* b : {"BM_UpdateAfterLoop", "BM_FirstLoopClosure", "BM_RelativeCovariancesNewestToAll",
                            "BM_RelativeCovariancesTenNearby"}) {
        const std::string name = std::string(b) + suffix;
        const double t = Get(name);
        if (t > 0 && base > 0) std::printf("  %-40s %9.3f ms = %8.1f x residual pass (%.3f ms)\n", name.c_str(), t, t / base, base);
      }
    }
    const double c100 = Get("BM_CandidateCovariances/100");
    for (const char* n : {"100", "1000", "5000"}) {
      const double fast = Get(std::string("BM_CandidateCovariances/") + n);
      const double full = Get(std::string("BM_CandidateCovariancesCeres/") + n);
      if (fast > 0 && c100 > 0)
        std::printf("  candidate covariances per closed submap at %5s submaps: %8.4f ms = %5.2f x at 100, "
                    "ceres::Covariance %9.3f ms (%.0f x)\n",
                    n, fast, fast / c100, full, full > 0 ? full / fast : 0.0);
    }
    const double u100 = Get("BM_UpdateAfterLoop/100"), u1000 = Get("BM_UpdateAfterLoop/1000");
    const double c1000 = Get("BM_UpdateAfterLoop/1000", cpu_ms_);
    if (u100 > 0 && u1000 > 0)
      std::printf("  update 1000 / update 100 submaps: %.1f x\n"
                  "  target ≤ 50 ms per update at 1000: wall %.1f ms %s, CPU %.1f ms %s "
                  "(wall > CPU when the machine is shared)\n",
                  u1000 / u100, u1000, u1000 <= 50.0 ? "met" : "NOT met", c1000, c1000 <= 50.0 ? "met" : "NOT met");
  }

 private:
  double Get(const std::string& name) const { return Get(name, ms_); }
  static double Get(const std::string& name, const std::map<std::string, double>& table) {
    for (const auto& [k, v] : table)
      if (k.rfind(name, 0) == 0) return v;
    return -1.0;
  }
  std::map<std::string, double> ms_, cpu_ms_;
};

}  // namespace
}  // namespace regolith::slam

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  regolith::slam::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}
