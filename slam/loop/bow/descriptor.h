#pragma once
// A 256-bit binary descriptor (ORB, 32 bytes) as four 64-bit words, so that the Hamming
// distance is four popcounts. Byte i of the OpenCV row is bits 8i..8i+7 (little endian).
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include <opencv2/core.hpp>

namespace regolith::slam::bow {

using Descriptor = std::array<uint64_t, 4>;
constexpr int kDescriptorBytes = 32;
constexpr int kDescriptorBits = 256;

inline int Hamming(const Descriptor& a, const Descriptor& b) {
  return __builtin_popcountll(a[0] ^ b[0]) + __builtin_popcountll(a[1] ^ b[1]) +
         __builtin_popcountll(a[2] ^ b[2]) + __builtin_popcountll(a[3] ^ b[3]);
}

inline Descriptor FromBytes(const uint8_t* bytes) {
  Descriptor d;
  std::memcpy(d.data(), bytes, kDescriptorBytes);
  return d;
}

inline void ToBytes(const Descriptor& d, uint8_t* bytes) { std::memcpy(bytes, d.data(), kDescriptorBytes); }

/// Rows of a CV_8U matrix with 32 columns (OpenCV ORB); throws std::invalid_argument otherwise.
std::vector<Descriptor> FromMat(const cv::Mat& descriptors);

/// Bitwise majority of `members` (DBoW2's FORB::meanValue: bit set when at least half are set).
Descriptor MajorityBits(const std::vector<const Descriptor*>& members);

}  // namespace regolith::slam::bow
