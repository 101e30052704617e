// Issue 7 benchmark: the 3D matcher on two real overlapping submaps of a simulated revisit.
//   bench_match3d [--dataset DIR] [google benchmark flags]
// DIR: a dataset written by `regolith simulate` (default: the quick lab_long scenario, simulated
// once into $TMPDIR/regolith_bench_match3d). SLAM runs with --matching none; the candidate pair
// with the highest overlap score is the pair benchmarked, its graph prior the prior.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "scenarios/dataset_slam.h"
#include "scenarios/run_metrics.h"
#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "slam/loop/match3d/correspondences.h"
#include "slam/loop/match3d/guided_correspondences.h"
#include "slam/loop/match3d/hypotheses.h"
#include "slam/loop/match3d/icp_refine.h"
#include "slam/loop/match3d/match3d_matcher.h"

namespace regolith {
namespace {

struct BenchPair {
  slam::SubmapPtr query, match;
  slam::UncertainPose prior;
  slam::Match3dConfig config;
  slam::SubmapFeaturesPtr query_features, match_features;
  Eigen::Isometry3d T_query_match_gt = Eigen::Isometry3d::Identity();  ///< from the dataset's ground truth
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
  std::map<int64_t, Eigen::Isometry3d> gt;
  for (const auto& p : dataset.ground_truth()) gt[p.t_ns] = p.T_world_body;
  const std::vector<Eigen::Isometry3d> origins = scenarios::GroundTruthOrigins({g_pair.query, g_pair.match}, gt);
  g_pair.T_query_match_gt = origins[0].inverse() * origins[1];
  g_pair.query_features = slam::ComputeSubmapFeatures(g_pair.query->id, *g_pair.query->cloud, g_pair.config,
                                                         g_pair.query->T_world_submap.linear());
  g_pair.match_features = slam::ComputeSubmapFeatures(g_pair.match->id, *g_pair.match->cloud, g_pair.config,
                                                         g_pair.match->T_world_submap.linear());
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
    f = slam::ComputeSubmapFeatures(g_pair.query->id, *g_pair.query->cloud, g_pair.config,
                                                         g_pair.query->T_world_submap.linear());
    benchmark::DoNotOptimize(f);
  }
  state.counters["points"] = static_cast<double>(g_pair.query->cloud->size());
  state.counters["downsampled"] = static_cast<double>(f->cloud->size());
  state.counters["keypoints"] = static_cast<double>(f->size());
}

// Where 3D recall is lost, against the exact relative pose: a correspondence is right when its two
// keypoints land within kRightM of each other under the true T_query_match; a match keypoint is
// repeated when some query keypoint lies that close to it.
constexpr double kRightM = 0.1;

std::vector<int> g_ranks;  // descriptor rank of the true partner of each repeated query keypoint

template <class InQuery, class Cloud>
void RecordTrueRank(size_t i, int, const InQuery& in_query, const Cloud& q, const std::vector<float>& dq,
                    const std::vector<float>& dm) {
  const size_t n = dm.size() / slam::kCshotSize;
  int partner = -1;
  double nearest = kRightM;
  for (size_t j = 0; j < n; ++j) {
    const double d = (in_query(static_cast<int>(j)) - q[i].getVector3fMap().template cast<double>()).norm();
    if (d < nearest) nearest = d, partner = static_cast<int>(j);
  }
  if (partner < 0) return;
  const auto dist2 = [&](size_t j) {
    double d2 = 0.0;
    for (int k = 0; k < slam::kCshotSize; ++k) {
      const double d = dq[i * slam::kCshotSize + k] - dm[j * slam::kCshotSize + k];
      d2 += d * d;
    }
    return d2;
  };
  const double d_true = dist2(partner);
  int rank = 0;
  for (size_t j = 0; j < n; ++j) rank += dist2(j) < d_true;
  g_ranks.push_back(rank);
}

void GroundTruthCounters(benchmark::State& state, const slam::DescriptorMatches& matches) {
  const auto& q = *g_pair.query_features->keypoints;
  const auto& m = *g_pair.match_features->keypoints;
  const auto in_query = [&](int j) { return g_pair.T_query_match_gt * m[j].getVector3fMap().cast<double>(); };
  int right = 0, repeated = 0, seen = 0;
  for (const auto& c : *matches.correspondences)  // index_query = match keypoint, index_match = query keypoint
    right += (in_query(c.index_query) - q[c.index_match].getVector3fMap().cast<double>()).norm() < kRightM;
  for (size_t j = 0; j < m.size(); ++j) {
    const Eigen::Vector3d p = in_query(static_cast<int>(j));
    double nearest = 1e9;
    for (const auto& k : q) nearest = std::min(nearest, (p - k.getVector3fMap().cast<double>()).norm());
    seen += nearest < 1.0;  // inside the query submap's keypoint cover at all
    repeated += nearest < kRightM;
  }
  state.counters["gt_right_correspondences"] = right;
  state.counters["gt_right_fraction"] = matches.correspondences->empty() ? 0.0 : double(right) / matches.correspondences->size();
  state.counters["gt_repeated_keypoints"] = repeated;
  // Lowe's ratio test on exact 2-NN (brute force), which the matcher does not use: how many pass
  // at 0.8 and how many of those are right.
  const auto& dq = g_pair.query_features->descriptors;
  const auto& dm = g_pair.match_features->descriptors;
  int ratio_pass = 0, ratio_right = 0;
  for (size_t i = 0; i < q.size(); ++i) {
    double best = 1e30, second = 1e30;
    int best_j = -1;
    for (size_t j = 0; j < m.size(); ++j) {
      double d2 = 0.0;
      for (int k = 0; k < slam::kCshotSize; ++k) {
        const double d = dq[i * slam::kCshotSize + k] - dm[j * slam::kCshotSize + k];
        d2 += d * d;
      }
      if (d2 < best) second = best, best = d2, best_j = static_cast<int>(j);
      else if (d2 < second) second = d2;
    }
    RecordTrueRank(i, best_j, in_query, q, dq, dm);
    if (best_j < 0 || best > 0.8 * 0.8 * second) continue;
    ++ratio_pass;
    ratio_right += (in_query(best_j) - q[i].getVector3fMap().cast<double>()).norm() < kRightM;
  }
  state.counters["ratio08_matches"] = ratio_pass;
  std::sort(g_ranks.begin(), g_ranks.end());
  int top5 = 0;
  for (int r : g_ranks) top5 += r < 5;
  state.counters["gt_true_partners"] = static_cast<double>(g_ranks.size());
  state.counters["gt_true_in_top5"] = top5;
  state.counters["gt_true_rank_median"] = g_ranks.empty() ? -1 : g_ranks[g_ranks.size() / 2];
  g_ranks.clear();
  state.counters["ratio08_right"] = ratio_right;
  state.counters["gt_keypoints_in_overlap"] = seen;
}

void PairCounters(benchmark::State& state, const slam::Match3dResult& r) {
  state.counters["correspondences"] = r.correspondences;
  state.counters["hypotheses"] = r.hypotheses;
  state.counters["accepted"] = r.result.accepted ? 1 : 0;
  state.counters["votes"] = r.votes;
  state.counters["fitness_m"] = r.icp.fitness_m;
  state.counters["overlap"] = r.icp.overlap;
  const Eigen::Isometry3d error = g_pair.T_query_match_gt.inverse() * r.result.T_query_match;
  state.counters["error_mm"] = 1000.0 * error.translation().norm();  // against the exact relative pose
  state.counters["error_deg"] = Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI;
}

// Where a pair's time goes: each stage of MatchFeatures timed once on its own [ms] (wall clock).
void StageCounters(benchmark::State& state, const slam::Match3dConfig& config) {
  const auto ms_since = [](std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  const slam::SubmapFeatures &q = *g_pair.query_features, &m = *g_pair.match_features;
  auto t0 = std::chrono::steady_clock::now();
  const slam::DescriptorMatches matches = slam::MatchDescriptors(q, m, config, config.exact_search);
  state.counters["stage_descriptors_ms"] = ms_since(t0);
  t0 = std::chrono::steady_clock::now();
  std::vector<slam::Hypothesis> hypotheses = slam::GroupCorrespondences(q, m, matches.correspondences, config);
  slam::GateByPrior(g_pair.prior, config, &hypotheses);
  state.counters["stage_hough_ms"] = ms_since(t0);
  const auto best = std::find_if(hypotheses.begin(), hypotheses.end(), [](const auto& h) { return h.consistent; });
  t0 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(slam::RefineIcp(q, m, best == hypotheses.end() ? g_pair.prior.T : best->T_query_match, config));
  state.counters["stage_icp_ms"] = ms_since(t0);
}

void BM_Match3dPair(benchmark::State& state) {
  const slam::Match3dMatcher matcher(g_pair.config);
  slam::Match3dResult r;
  for (auto _ : state) {
    r = matcher.MatchFeatures(*g_pair.query_features, *g_pair.match_features, g_pair.prior);
    benchmark::DoNotOptimize(r);
  }
  PairCounters(state, r);
  StageCounters(state, g_pair.config);
  const auto approx = slam::MatchDescriptors(*g_pair.query_features, *g_pair.match_features, g_pair.config, false);
  const auto exact = slam::MatchDescriptors(*g_pair.query_features, *g_pair.match_features, g_pair.config, true);
  state.counters["agreement"] = slam::Agreement(approx, exact);  // same NN as exact search [-]
  state.counters["exact_correspondences"] = static_cast<double>(exact.correspondences->size());
  GroundTruthCounters(state, approx);
  const slam::Match3dResult r_gt = matcher.MatchFeatures(*g_pair.query_features, *g_pair.match_features,
                                                         {g_pair.T_query_match_gt, g_pair.prior.cov});
  state.counters["accepted_with_true_prior"] = r_gt.result.accepted ? 1 : 0;
}

// The same pair with correspondences guided by the prior (match3d.guided): the ground-truth
// counters of the guided matches, and whether the guided matcher closes the pair.
void BM_Match3dPairGuided(benchmark::State& state) {
  slam::Match3dConfig config = g_pair.config;
  config.guided = true;
  const slam::Match3dMatcher matcher(config);
  slam::Match3dResult r;
  for (auto _ : state) {
    r = matcher.MatchFeatures(*g_pair.query_features, *g_pair.match_features, g_pair.prior);
    benchmark::DoNotOptimize(r);
  }
  PairCounters(state, r);
  GroundTruthCounters(state, slam::MatchDescriptorsGuided(*g_pair.query_features, *g_pair.match_features, g_pair.prior, config));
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

// The CSHOT support radius against the truth: how many descriptor matches are right, and whether
// the pair is accepted. Arg = radius [cm]; the LRF radius follows it.
void BM_Match3dShotRadius(benchmark::State& state) {
  slam::Match3dConfig config = g_pair.config;
  config.features.shot_radius_m = config.features.lrf_radius_m = state.range(0) / 100.0;
  slam::SubmapFeaturesPtr q, m;
  for (auto _ : state) {
    q = slam::ComputeSubmapFeatures(g_pair.query->id, *g_pair.query->cloud, config, g_pair.query->T_world_submap.linear());
    m = slam::ComputeSubmapFeatures(g_pair.match->id, *g_pair.match->cloud, config, g_pair.match->T_world_submap.linear());
  }
  const slam::SubmapFeaturesPtr saved_q = g_pair.query_features, saved_m = g_pair.match_features;
  g_pair.query_features = q, g_pair.match_features = m;
  GroundTruthCounters(state, slam::MatchDescriptors(*q, *m, config, false));
  const slam::Match3dResult r = slam::Match3dMatcher(config).MatchFeatures(*q, *m, g_pair.prior);
  PairCounters(state, r);
  g_pair.query_features = saved_q, g_pair.match_features = saved_m;
}

BENCHMARK(BM_Match3dSubmapFeatures)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Match3dPair)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_Match3dPairGuided)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_Match3dPairExactSearch)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Match3dShotRadius)->Unit(benchmark::kMillisecond)->Iterations(1)->Arg(25)->Arg(40)->Arg(60)->Arg(80);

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
