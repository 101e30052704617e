#pragma once
// Vocabulary files (issue 8):
//  - binary (ours, little endian): "RGVOCAB\0", u32 version = 1, u32 k, u32 L, u32 weighting,
//    u32 scoring (DBoW2 codes), u64 node count N (root excluded), then N records of 44 bytes:
//    u32 parent, f32 weight, u8 is_leaf, 3 pad bytes, 32 descriptor bytes. Loaded with one read.
//  - DBoW2 / ORB-SLAM text (ORBvoc.txt): "k L scoring weighting", then one line per node after
//    the root: "parent is_leaf d0 … d31 weight" (descriptor bytes as decimal integers).
// Every failure is a VocabularyError whose message starts with the file name.
#include <stdexcept>
#include <string>

#include "slam/loop/bow/vocabulary.h"

namespace regolith::slam::bow {

struct VocabularyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class VocabularyFormat { kBinary, kText };
/// ".txt" is the DBoW2 text format, anything else ours.
VocabularyFormat FormatOfPath(const std::string& path);

Vocabulary LoadBinaryVocabulary(const std::string& path);
Vocabulary LoadTextVocabulary(const std::string& path);
void SaveBinaryVocabulary(const Vocabulary& vocabulary, const std::string& path);
void SaveTextVocabulary(const Vocabulary& vocabulary, const std::string& path);

/// By FormatOfPath.
Vocabulary LoadVocabulary(const std::string& path);
void SaveVocabulary(const Vocabulary& vocabulary, const std::string& path);

}  // namespace regolith::slam::bow
