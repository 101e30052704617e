#include "slam/loop/bow/bow_vector.h"

#include <cmath>

namespace regolith::slam::bow {

double L1Score(const BowVector& v, const BowVector& w) {
  double norm_v = 0.0, norm_w = 0.0;
  for (const auto& e : v) norm_v += std::abs(e.second);
  for (const auto& e : w) norm_w += std::abs(e.second);
  if (norm_v <= 0.0 || norm_w <= 0.0) return 0.0;
  double common = 0.0;
  auto a = v.begin(), b = w.begin();
  while (a != v.end() && b != w.end()) {
    if (a->first < b->first) {
      ++a;
    } else if (b->first < a->first) {
      ++b;
    } else {
      const double x = a->second / norm_v, y = b->second / norm_w;
      common += std::abs(x - y) - std::abs(x) - std::abs(y);
      ++a;
      ++b;
    }
  }
  return -0.5 * common;
}

void NormalizeL1(BowVector* v) {
  double norm = 0.0;
  for (const auto& e : *v) norm += std::abs(e.second);
  if (norm <= 0.0) return;
  for (auto& e : *v) e.second /= norm;
}

}  // namespace regolith::slam::bow
