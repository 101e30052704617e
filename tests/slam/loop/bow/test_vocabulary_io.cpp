// Issue 8, formats: DBoW2 text round trip is exact, binary and text agree, and truncated or
// corrupt files are one clear error naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "slam/loop/bow/trainer.h"
#include "slam/loop/bow/vocabulary_io.h"
#include "tests/slam/loop/bow/random_descriptors.h"

namespace regolith::slam::bow {
namespace {

namespace fs = std::filesystem;

class VocabularyIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regolith_vocab_io_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    TrainerConfig config;
    config.k = 6;
    config.levels = 3;
    images_ = testing::ClusteredImages(20, 100, 200, 31);
    vocabulary_ = std::make_unique<Vocabulary>(TrainVocabulary(images_, config));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string Slurp(const std::string& path) {
    std::ifstream is(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>()};
  }
  static void Write(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
  }
  // The error message of loading `path`; fails the test if it loads.
  static std::string LoadError(const std::string& path) {
    try {
      LoadVocabulary(path);
    } catch (const VocabularyError& e) {
      return e.what();
    }
    ADD_FAILURE() << path << " loaded";
    return "";
  }
  fs::path dir_;
  std::vector<std::vector<Descriptor>> images_;
  std::unique_ptr<Vocabulary> vocabulary_;
};

void ExpectSameTable(const Vocabulary& a, const Vocabulary& b) {
  ASSERT_EQ(a.NumNodes(), b.NumNodes());
  EXPECT_EQ(a.k(), b.k());
  EXPECT_EQ(a.levels(), b.levels());
  EXPECT_EQ(a.weighting(), b.weighting());
  for (size_t i = 1; i < a.NumNodes(); ++i) {
    EXPECT_EQ(a.nodes()[i].parent, b.nodes()[i].parent) << "node " << i;
    EXPECT_EQ(a.nodes()[i].is_leaf, b.nodes()[i].is_leaf) << "node " << i;
    EXPECT_EQ(a.nodes()[i].weight, b.nodes()[i].weight) << "node " << i;
    EXPECT_EQ(a.nodes()[i].descriptor, b.nodes()[i].descriptor) << "node " << i;
  }
}

TEST_F(VocabularyIo, TextWriteReadRoundTripIsExact) {
  SaveTextVocabulary(*vocabulary_, Path("v.txt"));
  const Vocabulary back = LoadTextVocabulary(Path("v.txt"));
  ExpectSameTable(*vocabulary_, back);
  SaveTextVocabulary(back, Path("again.txt"));
  EXPECT_EQ(Slurp(Path("v.txt")), Slurp(Path("again.txt")));
}

TEST_F(VocabularyIo, BinaryAndTextGiveTheSameWordsAndWeights) {
  SaveVocabulary(*vocabulary_, Path("v.bin"));
  SaveVocabulary(*vocabulary_, Path("v.txt"));
  const Vocabulary binary = LoadVocabulary(Path("v.bin")), text = LoadVocabulary(Path("v.txt"));
  ExpectSameTable(binary, text);
  for (const auto& image : images_) EXPECT_EQ(binary.Transform(image), text.Transform(image));
}

TEST_F(VocabularyIo, ReadsTheDbow2HeaderAndNodeLines) {
  // ORBvoc.txt layout: "k L scoring weighting", then "parent is_leaf d0..d31 weight".
  std::string text = "2 1  0 0\n";
  for (int leaf = 0; leaf < 2; ++leaf) {
    text += "0 1";
    for (int b = 0; b < 32; ++b) text += " " + std::to_string(leaf ? 255 : 0);
    text += leaf ? " 0.75\n" : " 0.25\n";
  }
  Write(Path("orb.txt"), text);
  const Vocabulary v = LoadVocabulary(Path("orb.txt"));
  EXPECT_EQ(v.NumWords(), 2u);
  EXPECT_EQ(v.weighting(), Weighting::kTfIdf);
  EXPECT_EQ(v.WordOf(Descriptor{~0ull, ~0ull, ~0ull, 1}), 1u);
  EXPECT_FLOAT_EQ(v.nodes()[v.WordNode(1)].weight, 0.75f);
}

TEST_F(VocabularyIo, CorruptFilesAreOneClearErrorNamingTheFile) {
  SaveVocabulary(*vocabulary_, Path("v.bin"));
  SaveVocabulary(*vocabulary_, Path("v.txt"));
  const std::string binary = Slurp(Path("v.bin")), text = Slurp(Path("v.txt"));
  struct Case {
    std::string name, bytes, expect;
  };
  std::string bad_magic = binary;
  bad_magic[0] = 'X';
  std::string too_many = binary;  // header node count beyond what k = 6, L = 3 allows
  const uint64_t huge = 1000000;
  std::memcpy(&too_many[28], &huge, sizeof(huge));
  std::string short_line = text;  // the first node line loses its weight
  const size_t eol = short_line.find('\n', short_line.find('\n') + 1);
  short_line.erase(short_line.rfind(' ', eol), eol - short_line.rfind(' ', eol));
  // Found by tools/fuzz (fuzz_vocabulary): the binary reader took any weight (the text reader
  // refused negative ones but not an infinite one). The first node's weight sits after the
  // 36-byte header and its parent index.
  std::string negative = binary, nan_weight = binary, inf_text = text;
  const float minus = -1.75f, nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&negative[36 + 4], &minus, sizeof(minus));
  std::memcpy(&nan_weight[36 + 4], &nan, sizeof(nan));
  const size_t line2_end = inf_text.find('\n', inf_text.find('\n') + 1);
  const size_t weight_at = inf_text.rfind(' ', line2_end) + 1;
  inf_text.replace(weight_at, line2_end - weight_at, "inf");
  std::string deep = binary;  // L = 40; at L = 2^31 - 1 (tests/fuzz/found/) the loader spun for minutes
  const uint32_t levels = 40;
  std::memcpy(&deep[8 + 8], &levels, sizeof(levels));
  const std::vector<Case> cases{
      {"deep.bin", deep, "k = 6, L = 40: k must be >= 2 and L in [1, 32]"},
      {"negative.bin", negative, "node 1: weight -1.750000 is not a number >= 0"},
      {"nan.bin", nan_weight, "node 1: weight"},
      {"inf.txt", inf_text, "line 2: weight must be a finite number >= 0"},
      {"magic.bin", bad_magic, "wrong magic"},
      {"truncated.bin", binary.substr(0, binary.size() / 2), "truncated"},
      {"header.bin", binary.substr(0, 20), "truncated"},
      {"count.bin", too_many, "does not fit k = 6, L = 3"},
      {"trailing.bin", binary + "x", "bytes after"},
      {"truncated.txt", text.substr(0, text.size() / 2), "truncated: the last line"},
      {"cut_at_line.txt", text.substr(0, text.rfind('\n', text.size() / 2) + 1), "not a leaf"},
      {"short_line.txt", short_line, "line 2: expected 35 values"},
      {"header.txt", "10 6\n", "line 1"},
      {"too_many.txt", "2 1 0 0\n" + text.substr(text.find('\n') + 1), "more nodes than k = 2, L = 1"},
      {"scoring.txt", "6 3 2 0\n" + text.substr(text.find('\n') + 1), "scoring code 2"},
  };
  for (const Case& c : cases) {
    Write(Path(c.name), c.bytes);
    const std::string error = LoadError(Path(c.name));
    EXPECT_EQ(error.rfind(Path(c.name) + ": ", 0), 0u) << c.name << ": " << error;
    EXPECT_NE(error.find(c.expect), std::string::npos) << c.name << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << c.name << ": one line";
  }
  EXPECT_NE(LoadError(Path("missing.bin")).find("cannot open"), std::string::npos);
}

// Issue 35: DBoW2's header is "k L scoring weighting". Every weighting code goes through the
// text format both ways (written in the fourth field, read back from it), and every scoring code
// but L1 is refused by name, so that the two fields cannot be swapped unnoticed.
TEST_F(VocabularyIo, EveryWeightingAndScoringCodeGoesThroughTheTextHeader) {
  const std::string nodes = Slurp([this] {
    SaveTextVocabulary(*vocabulary_, Path("v.txt"));
    return Path("v.txt");
  }());
  const std::string body = nodes.substr(nodes.find('\n') + 1);
  for (int weighting = 0; weighting <= 3; ++weighting) {
    const Vocabulary coded(vocabulary_->k(), vocabulary_->levels(), static_cast<Weighting>(weighting), Scoring::kL1,
                           vocabulary_->nodes());
    SaveTextVocabulary(coded, Path("w.txt"));
    const std::string text = Slurp(Path("w.txt"));
    EXPECT_EQ(text.substr(0, text.find('\n')), "6 3 0 " + std::to_string(weighting)) << "weighting code " << weighting;
    EXPECT_EQ(LoadTextVocabulary(Path("w.txt")).weighting(), static_cast<Weighting>(weighting))
        << "weighting code " << weighting << " read back";
    Write(Path("h.txt"), "6 3 0 " + std::to_string(weighting) + "\n" + body);
    EXPECT_EQ(LoadTextVocabulary(Path("h.txt")).weighting(), static_cast<Weighting>(weighting))
        << "weighting code " << weighting << " from a DBoW2 header";
  }
  for (int scoring = 1; scoring <= 5; ++scoring) {
    const std::string name = "scoring" + std::to_string(scoring) + ".txt";
    Write(Path(name), "6 3 " + std::to_string(scoring) + " 1\n" + body);
    const std::string error = LoadError(Path(name));
    EXPECT_NE(error.find("scoring code " + std::to_string(scoring)), std::string::npos) << name << ": " << error;
  }
}

// Issue 35: a DBoW2 text vocabulary cut after 100 bytes (the header "2 1 0 0" and one node line
// whose weight is cut to "0.") was read as a valid 2-node, 1-word vocabulary. Every line of a
// DBoW2 text file ends with a newline, so a file cut mid-line is truncated.
TEST_F(VocabularyIo, ATextFileCutMidLineIsTruncatedEvenWhenTheCutLeavesANumber) {
  std::string text = "2 1 0 0\n";
  for (int leaf = 0; leaf < 2; ++leaf) {
    text += "0 1";
    for (int b = 0; b < 32; ++b) text += " " + std::to_string(leaf ? 255 : 0);
    text += " 0.693147182\n";
  }
  Write(Path("whole.txt"), text);
  EXPECT_EQ(LoadVocabulary(Path("whole.txt")).NumWords(), 2u) << "the uncut file is valid";
  const std::string cut = text.substr(0, text.find(" 0.693147182\n") + 3);  // "... 0."
  ASSERT_EQ(cut.substr(cut.size() - 3), " 0.");
  Write(Path("cut.txt"), cut);
  const std::string error = LoadError(Path("cut.txt"));
  EXPECT_EQ(error.rfind(Path("cut.txt") + ": truncated", 0), 0u) << error;
  EXPECT_NE(error.find("line (2)"), std::string::npos) << "names the cut line: " << error;
}

}  // namespace
}  // namespace regolith::slam::bow
