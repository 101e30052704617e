#pragma once
// Test helper: summary of relative depth errors (z − z_gt)/z_gt. The median alone hides a scale
// bias, so SGM depth tests bound the signed mean and the 90th percentile of |error| too.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace regolith::slam::testing {

struct ErrorStats {
  double median_abs = 0.0;   ///< median of |e|
  double mean_signed = 0.0;  ///< mean of e (scale bias)
  double p90_abs = 0.0;      ///< 90th percentile of |e|
};

inline ErrorStats Stats(const std::vector<double>& signed_errors) {
  ErrorStats s;
  if (signed_errors.empty()) return s;
  s.mean_signed = std::accumulate(signed_errors.begin(), signed_errors.end(), 0.0) / signed_errors.size();
  std::vector<double> a(signed_errors.size());
  std::transform(signed_errors.begin(), signed_errors.end(), a.begin(), [](double e) { return std::abs(e); });
  auto quantile = [&a](double q) {
    auto it = a.begin() + static_cast<std::ptrdiff_t>(q * (a.size() - 1));
    std::nth_element(a.begin(), it, a.end());
    return *it;
  };
  s.median_abs = quantile(0.5);
  s.p90_abs = quantile(0.9);
  return s;
}

}  // namespace regolith::slam::testing
