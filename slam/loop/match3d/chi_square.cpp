#include "slam/loop/match3d/chi_square.h"

#include <cmath>

namespace regolith::slam {
namespace {

/// x with cdf(x) = p, for an increasing cdf on [0, ∞) (bracket by doubling, then bisection).
template <class Cdf>
double Quantile(const Cdf& cdf, double p) {
  double lo = 0.0, hi = 1.0;
  while (cdf(hi) < p && hi < 1e6) hi *= 2.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

// F(x) = P(3, x/2) = 1 − e^{−x/2}·(1 + x/2 + x²/8) for 6 degrees of freedom.
double ChiSquare6Quantile(double p) {
  return Quantile([](double x) { return 1.0 - std::exp(-0.5 * x) * (1.0 + 0.5 * x + x * x / 8.0); }, p);
}

// F(x) = erf(√(x/2)) − √(2x/π)·e^{−x/2} for 3 degrees of freedom.
double ChiSquare3Quantile(double p) {
  return Quantile([](double x) { return std::erf(std::sqrt(0.5 * x)) - std::sqrt(2.0 * x / M_PI) * std::exp(-0.5 * x); }, p);
}

}  // namespace regolith::slam
