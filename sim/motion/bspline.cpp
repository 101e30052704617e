#include "sim/motion/bspline.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace regolith::sim::motion {
namespace {

constexpr int kP = 5;  // quintic
constexpr int kDers = 3;

// Non-zero basis functions N_{span-p..span, p}(u) and their derivatives up to kDers
// (Piegl & Tiller A2.3).
void BasisDerivatives(int span, double u, const std::vector<double>& knots,
                      double ders[kDers + 1][kP + 1]) {
  double ndu[kP + 1][kP + 1], left[kP + 1], right[kP + 1], a[2][kP + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= kP; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= kP; ++j) ders[0][j] = ndu[j][kP];
  for (int r = 0; r <= kP; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= kDers; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = kP - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : kP - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = kP;
  for (int k = 1; k <= kDers; ++k) {
    for (int j = 0; j <= kP; ++j) ders[k][j] *= factor;
    factor *= kP - k;
  }
}

}  // namespace

template <int Dim>
QuinticBSpline<Dim>::QuinticBSpline(double length, int intervals, const std::function<Vector(double)>& f,
                                    const SplineOptions& options)
    : length_(length), knot_step_(length / intervals), intervals_(intervals) {
  assert(length > 0.0 && intervals >= 1);
  // Clamped knot vector: p+1 zeros, the interior knots, p+1 copies of the length.
  knots_.assign(kP, 0.0);
  for (int j = 0; j <= intervals; ++j) knots_.push_back(j == intervals ? length : j * knot_step_);
  knots_.insert(knots_.end(), kP, length);
  const int count = intervals + kP;
  std::vector<double> greville(count);
  std::vector<Vector> samples(count);
  for (int i = 0; i < count; ++i) {
    double sum = 0.0;
    for (int j = 1; j <= kP; ++j) sum += knots_[i + j];
    greville[i] = std::clamp(sum / kP, 0.0, length);
    samples[i] = f(greville[i]);
  }
  control_ = samples;
  if (options.exact_end_slopes) {
    // A clamped spline leaves its ends along P1 − P0; with P1 = f(ξ1) that is a chord, not the
    // tangent. Use the end derivatives (one-sided second-order differences) instead; linear f is
    // still reproduced exactly.
    const double step = 1e-3 * knot_step_, greville1 = knot_step_ / kP;
    const Vector slope0 = (-3.0 * samples[0] + 4.0 * f(step) - f(2.0 * step)) / (2.0 * step);
    const Vector slope1 =
        (3.0 * samples[count - 1] - 4.0 * f(length - step) + f(length - 2.0 * step)) / (2.0 * step);
    control_[1] = control_[0] + greville1 * slope0;
    control_[count - 2] = control_[count - 1] - greville1 * slope1;
  }
}

template <int Dim>
void QuinticBSpline<Dim>::Evaluate(double u, Vector* value, Vector* d1, Vector* d2, Vector* d3) const {
  u = std::clamp(u, 0.0, length_);
  const int interval = std::min(static_cast<int>(u / knot_step_), intervals_ - 1);
  const int span = kP + interval;
  double ders[kDers + 1][kP + 1];
  BasisDerivatives(span, u, knots_, ders);
  Vector* outputs[kDers + 1] = {value, d1, d2, d3};
  for (int k = 0; k <= kDers; ++k) {
    if (!outputs[k]) continue;
    Vector sum = Vector::Zero();
    for (int j = 0; j <= kP; ++j) sum += ders[k][j] * control_[span - kP + j];
    *outputs[k] = sum;
  }
}

template class QuinticBSpline<3>;

}  // namespace regolith::sim::motion
