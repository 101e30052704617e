// Bag-of-words speed (issue 8), on a full k = 10, L = 6 tree (1,111,110 nodes, 10^6 words,
// the ORBvoc.txt shape) with random centres, and images drawn from a world of 100,000
// landmarks (each image 1000 ORB-like descriptors from a sliding window of the world, 10 bits
// flipped), so that consecutive images share words as a rover's do.
//   BM_BowTransform       one image's 1000 features -> BoW vector + direct index (level 2)
//   BM_BowQuery/N         one query over a database of N images
//   BM_BowLoadBinary/Text the same tree from our binary format and from DBoW2 text
// Anchors (issue 8): DBoW2 3 ms per transform and 5 ms per query over 19,000 images; ORB-SLAM2
// about 12 s to load ORBvoc.txt. The binary ÷ text load ratio is printed after the run.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include "slam/loop/bow/database.h"
#include "slam/loop/bow/vocabulary_io.h"

namespace {

using namespace regolith::slam::bow;

std::shared_ptr<const Vocabulary> FullTree() {
  static std::shared_ptr<const Vocabulary> vocabulary = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<float> weight(0.1f, 5.0f);
    std::vector<VocabularyNode> nodes(1);
    std::vector<uint32_t> level{0};
    for (int l = 1; l <= 6; ++l) {
      std::vector<uint32_t> next;
      for (uint32_t parent : level)
        for (int c = 0; c < 10; ++c) {
          VocabularyNode n;
          n.parent = parent;
          n.descriptor = {rng(), rng(), rng(), rng()};
          n.is_leaf = l == 6;
          n.weight = n.is_leaf ? weight(rng) : 0.0f;
          nodes.push_back(n);
          next.push_back(static_cast<uint32_t>(nodes.size() - 1));
        }
      level = std::move(next);
    }
    return std::make_shared<const Vocabulary>(10, 6, Weighting::kTfIdf, Scoring::kL1, std::move(nodes));
  }();
  return vocabulary;
}

std::vector<Descriptor> Image(int index, uint64_t noise_seed) {
  static const std::vector<Descriptor> world = [] {
    std::mt19937_64 rng(2);
    std::vector<Descriptor> w(100000);
    for (auto& d : w) d = {rng(), rng(), rng(), rng()};
    return w;
  }();
  std::mt19937_64 rng(noise_seed * 1000003ull + static_cast<uint64_t>(index));
  std::vector<Descriptor> image(1000);
  const size_t start = static_cast<size_t>(index) * 50;
  for (auto& d : image) {
    d = world[(start + rng() % 3000) % world.size()];
    for (int f = 0; f < 10; ++f) {
      const int bit = static_cast<int>(rng() % 256);
      d[static_cast<size_t>(bit / 64)] ^= 1ull << (bit % 64);
    }
  }
  return image;
}

void BM_BowTransform(benchmark::State& state) {
  const auto vocabulary = FullTree();
  const std::vector<Descriptor> image = Image(0, 1);
  FeatureVector direct;
  for (auto _ : state) benchmark::DoNotOptimize(vocabulary->Transform(image, &direct, 2));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(image.size()));
}
BENCHMARK(BM_BowTransform)->Unit(benchmark::kMillisecond);

void BM_BowQuery(benchmark::State& state) {
  static std::map<int64_t, std::unique_ptr<Database>> databases;
  const int64_t n = state.range(0);
  auto& db = databases[n];
  if (!db) {
    db = std::make_unique<Database>(FullTree(), 2);
    for (int i = 0; i < n; ++i) db->Add(Image(i, 1));
  }
  const BowVector query = FullTree()->Transform(Image(static_cast<int>(n / 2), 2));
  for (auto _ : state) benchmark::DoNotOptimize(db->Query(query, 10));
}
BENCHMARK(BM_BowQuery)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

std::string TreePath(const char* extension) {
  return (std::filesystem::temp_directory_path() / ("regolith_bench_bow_" + std::to_string(::getpid()))).string() +
         extension;
}

std::string TreeFile(const char* extension) {
  const std::string path = TreePath(extension);
  if (!std::filesystem::exists(path)) SaveVocabulary(*FullTree(), path);
  return path;
}

std::map<std::string, double> load_seconds;  // mean per format, for the ratio

void Load(benchmark::State& state, const char* extension) {
  const std::string path = TreeFile(extension);
  double total = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const Vocabulary v = LoadVocabulary(path);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(v.NumWords());
  }
  load_seconds[extension] = total / static_cast<double>(state.iterations());
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}
void BM_BowLoadBinary(benchmark::State& state) { Load(state, ".bin"); }
void BM_BowLoadText(benchmark::State& state) { Load(state, ".txt"); }
BENCHMARK(BM_BowLoadBinary)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BowLoadText)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (load_seconds.count(".bin") && load_seconds.count(".txt")) {
    std::printf("load k=10 L=6: binary %.1f ms, text %.1f ms, binary/text ratio %.4f\n", 1e3 * load_seconds[".bin"],
                1e3 * load_seconds[".txt"], load_seconds[".bin"] / load_seconds[".txt"]);
  }
  for (const char* extension : {".bin", ".txt"}) std::filesystem::remove(TreePath(extension));
  return 0;
}
