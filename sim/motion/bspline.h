#pragma once
// Clamped uniform quintic B-spline of a vector function of one parameter, built by Schoenberg's
// variation-diminishing approximation: control point i = f(Greville abscissa i) (de Boor,
// "A Practical Guide to Splines", ch. XI). It reproduces linear functions exactly, passes through
// f at both ends, is C4 inside, smooths detail shorter than the knot spacing, and its derivatives
// are analytic (Piegl & Tiller, "The NURBS Book", A2.3).
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace regolith::sim::motion {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct SplineOptions {
  /// Set the end derivatives to f's (else the ends leave along a chord to f(ξ1)).
  bool exact_end_slopes = false;
};

template <int Dim>
class QuinticBSpline {
 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;
  static constexpr int kDegree = 5;
  /// Approximates f over [0, length] with `intervals` equal knot intervals (length > 0).
  QuinticBSpline(double length, int intervals, const std::function<Vector(double)>& f,
                 const SplineOptions& options = {});
  /// Value and first to third derivative with respect to the parameter (null = not wanted);
  /// u is clamped to [0, length].
  void Evaluate(double u, Vector* value, Vector* d1, Vector* d2, Vector* d3 = nullptr) const;
  double length() const { return length_; }

 private:
  double length_;
  double knot_step_;
  int intervals_;
  std::vector<double> knots_;
  std::vector<Vector> control_;
};

}  // namespace regolith::sim::motion
