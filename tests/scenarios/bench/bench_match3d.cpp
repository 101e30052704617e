// Issue 7 benchmark: the 3D matcher on two real overlapping submaps of a simulated revisit.
//   bench_match3d [--dataset DIR] [google benchmark flags]
// DIR: a dataset written by `regolith simulate` (default: the quick lab_long scenario, simulated
// once into $TMPDIR/regolith_bench_match3d). SLAM runs with --matching none; the candidate pair
// with the highest overlap score is the pair benchmarked, its graph prior the prior.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "scenarios/dataset_slam.h"
#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "slam/loop/match3d/correspondences.h"
#include "slam/loop/match3d/match3d_matcher.h"

namespace regolith {
namespace {

struct BenchPair {
  slam::SubmapPtr query, match;
  slam::UncertainPose prior;
  slam::Match3dConfig config;
  slam::SubmapFeaturesPtr query_features, match_features;
};
BenchPair g_pair;

std::string DefaultDataset() {
  const auto dir = std::filesystem::temp_directory_path() / "regolith_bench_match3d";
  if (!std::filesystem::exists(dir / "mav0")) {
    std::printf("simulating the quick lab_long scenario into %s ...\n", dir.c_str());
    const auto scenario = scenarios::LoadScenario(std::string(REGOLITH_SOURCE_DIR) + "/scenarios/lab_long.yaml", {true});
    scenarios::SimulateOptions options;
    options.write_kitti = false;
    scenarios::SimulateToDataset(scenario, dir.string(), options);
  }
  return dir.string();
}

void Load(const std::string& dataset_dir) {
  const auto dataset = slam::io::EurocDataset::Open(dataset_dir);
  scenarios::SlamSettings settings;
  scenarios::ApplyDatasetScenario(dataset_dir, &settings);
  g_pair.config = settings.pipeline.match3d;
  settings.pipeline.matching = slam::MatchingStrategy::kNone;
  const scenarios::SlamRunResult run = scenarios::RunSlamOnDataset(dataset, settings);
  const slam::ConstraintRecord* best = nullptr;
  for (const auto& c : run.pipeline->constraints()) {
    if (!best || c.overlap_score > best->overlap_score) best = &c;
  }
  if (!best) throw std::runtime_error(dataset_dir + ": no candidate pair of submaps (no revisit?)");
  g_pair.query = run.pipeline->submaps().at(best->query_id);
  g_pair.match = run.pipeline->submaps().at(best->match_id);
  g_pair.prior = {best->T_query_match, best->cov};
  g_pair.query_features = slam::ComputeSubmapFeatures(g_pair.query->id, *g_pair.query->cloud, g_pair.config);
  g_pair.match_features = slam::ComputeSubmapFeatures(g_pair.match->id, *g_pair.match->cloud, g_pair.config);
  std::printf("pair: submap %ld (%zu points, %zu keypoints) vs %ld (%zu points, %zu keypoints), overlap score %.2f\n",
              static_cast<long>(best->query_id), g_pair.query->cloud->size(), g_pair.query_features->size(),
              static_cast<long>(best->match_id), g_pair.match->cloud->size(), g_pair.match_features->size(),
              best->overlap_score);
}

double MatchSeconds(const slam::Match3dConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(slam::Match3dMatcher(config).MatchFeatures(*g_pair.query_features, *g_pair.match_features,
                                                                       g_pair.prior));
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_Match3dSubmapFeatures(benchmark::State& state) {
  slam::SubmapFeaturesPtr f;
  for (auto _ : state) {
    f = slam::ComputeSubmapFeatures(g_pair.query->id, *g_pair.query->cloud, g_pair.config);
    benchmark::DoNotOptimize(f);
  }
  state.counters["points"] = static_cast<double>(g_pair.query->cloud->size());
  state.counters["downsampled"] = static_cast<double>(f->cloud->size());
  state.counters["keypoints"] = static_cast<double>(f->size());
}

void PairCounters(benchmark::State& state, const slam::Match3dResult& r) {
  state.counters["correspondences"] = r.correspondences;
  state.counters["hypotheses"] = r.hypotheses;
  state.counters["accepted"] = r.result.accepted ? 1 : 0;
  state.counters["votes"] = r.votes;
  state.counters["fitness_m"] = r.icp.fitness_m;
  state.counters["overlap"] = r.icp.overlap;
}

void BM_Match3dPair(benchmark::State& state) {
  const slam::Match3dMatcher matcher(g_pair.config);
  slam::Match3dResult r;
  for (auto _ : state) {
    r = matcher.MatchFeatures(*g_pair.query_features, *g_pair.match_features, g_pair.prior);
    benchmark::DoNotOptimize(r);
  }
  PairCounters(state, r);
  const auto approx = slam::MatchDescriptors(*g_pair.query_features, *g_pair.match_features, g_pair.config, false);
  const auto exact = slam::MatchDescriptors(*g_pair.query_features, *g_pair.match_features, g_pair.config, true);
  state.counters["agreement"] = slam::Agreement(approx, exact);  // same NN as exact search [-]
  state.counters["exact_correspondences"] = static_cast<double>(exact.correspondences->size());
}

// The same pair with an exact kd-tree: the baseline. ratio = exact time / approximate time,
// the approximate time measured here in the same run.
void BM_Match3dPairExactSearch(benchmark::State& state) {
  slam::Match3dConfig exact = g_pair.config;
  exact.exact_search = true;
  const double approx_s = MatchSeconds(g_pair.config);
  const slam::Match3dMatcher matcher(exact);
  slam::Match3dResult r;
  double total_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    r = matcher.MatchFeatures(*g_pair.query_features, *g_pair.match_features, g_pair.prior);
    total_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(r);
  }
  PairCounters(state, r);
  state.counters["ratio"] = total_s / state.iterations() / approx_s;
  const auto a = slam::MatchDescriptors(*g_pair.query_features, *g_pair.match_features, g_pair.config, false);
  const auto e = slam::MatchDescriptors(*g_pair.query_features, *g_pair.match_features, exact, true);
  state.counters["agreement"] = slam::Agreement(a, e);
}

BENCHMARK(BM_Match3dSubmapFeatures)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Match3dPair)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_Match3dPairExactSearch)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace regolith

int main(int argc, char** argv) {
  std::string dataset;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--dataset") == 0 && i + 1 < argc) {
      dataset = argv[++i];
    } else {
      args.push_back(argv[i]);
    }
  }
  try {
    regolith::Load(dataset.empty() ? regolith::DefaultDataset() : dataset);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_match3d: %s\n", e.what());
    return 1;
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
