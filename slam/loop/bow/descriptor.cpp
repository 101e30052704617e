#include "slam/loop/bow/descriptor.h"

#include <stdexcept>
#include <string>

namespace regolith::slam::bow {

std::vector<Descriptor> FromMat(const cv::Mat& descriptors) {
  if (descriptors.empty()) return {};
  if (descriptors.type() != CV_8U || descriptors.cols != kDescriptorBytes) {
    throw std::invalid_argument("bow: descriptors must be CV_8U with 32 columns (256-bit ORB), got type " +
                                std::to_string(descriptors.type()) + " with " + std::to_string(descriptors.cols) +
                                " columns");
  }
  std::vector<Descriptor> out(static_cast<size_t>(descriptors.rows));
  for (int r = 0; r < descriptors.rows; ++r) out[static_cast<size_t>(r)] = FromBytes(descriptors.ptr<uint8_t>(r));
  return out;
}

Descriptor MajorityBits(const std::vector<const Descriptor*>& members) {
  Descriptor out{0, 0, 0, 0};
  if (members.empty()) return out;
  std::array<int, kDescriptorBits> count{};
  for (const Descriptor* d : members) {
    for (int w = 0; w < 4; ++w) {
      uint64_t bits = (*d)[static_cast<size_t>(w)];
      while (bits) {
        count[static_cast<size_t>(w * 64 + __builtin_ctzll(bits))]++;
        bits &= bits - 1;
      }
    }
  }
  const size_t half = members.size() / 2 + members.size() % 2;  // ceil(n/2), as DBoW2
  for (int b = 0; b < kDescriptorBits; ++b) {
    if (static_cast<size_t>(count[static_cast<size_t>(b)]) >= half) out[static_cast<size_t>(b / 64)] |= 1ull << (b % 64);
  }
  return out;
}

}  // namespace regolith::slam::bow
