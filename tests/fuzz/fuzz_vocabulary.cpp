// libFuzzer target: both vocabulary readers (slam/loop/bow/vocabulary_io.h). The first byte picks
// regolith's binary format or the DBoW2 text format, the rest is the file. A vocabulary that
// loads must have finite, non-negative weights and a tree every descriptor descends to a word.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "slam/loop/bow/vocabulary_io.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

/// k = 2, L = 2: two inner nodes, four words, in both formats.
void WriteVocabularySeeds(const std::string& dir) {
  using namespace regolith::slam::bow;
  std::vector<VocabularyNode> nodes(7);
  for (uint32_t i = 1; i <= 6; ++i) {
    nodes[i].parent = i <= 2 ? 0 : (i <= 4 ? 1 : 2);
    nodes[i].is_leaf = i > 2;
    nodes[i].weight = nodes[i].is_leaf ? 0.5f * static_cast<float>(i) : 0.0f;
    nodes[i].descriptor = Descriptor{i * 0x0101010101010101ull, i, ~uint64_t{i}, 0};
  }
  const Vocabulary v(2, 2, Weighting::kTfIdf, Scoring::kL1, nodes);
  for (int text = 0; text < 2; ++text) {
    const std::string file = regolith::fuzz::ScratchPath(text ? "seed.txt" : "seed.bin");
    SaveVocabulary(v, file);
    std::ifstream is(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    regolith::fuzz::WriteSeed(dir, text ? "k2_l2.txt" : "k2_l2.bin", text, bytes);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = regolith::fuzz::SeedDirAsked()) {
    WriteVocabularySeeds(dir);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace regolith;
  if (size == 0) return 0;
  const bool text = data[0] % 2 == 1;
  const std::string path = fuzz::ScratchPath(text ? "vocabulary.txt" : "vocabulary.bin");
  fuzz::WriteBytes(path, data + 1, size - 1);
  try {
    const slam::bow::Vocabulary v = text ? slam::bow::LoadTextVocabulary(path) : slam::bow::LoadBinaryVocabulary(path);
    for (const auto& node : v.nodes())
      if (!(node.weight >= 0.0f) || !std::isfinite(node.weight))
        fuzz::Broken("vocabulary weights are finite and >= 0", std::to_string(node.weight));
    for (uint64_t bits : {uint64_t{0}, ~uint64_t{0}, uint64_t{0x5555555555555555}}) {
      const uint32_t word = v.WordOf(slam::bow::Descriptor{bits, bits, bits, bits});
      if (word >= v.NumWords()) fuzz::Broken("WordOf returns a word of the vocabulary", std::to_string(word));
    }
  } catch (const std::exception& e) {
    fuzz::CheckNamesFile(e, path);
  }
  return 0;
}
