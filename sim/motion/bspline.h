#pragma once
// Clamped uniform quintic B-spline of a 6-vector function of one parameter, built by Schoenberg's
// variation-diminishing approximation: control point i = f(Greville abscissa i) (de Boor,
// "A Practical Guide to Splines", ch. XI). It reproduces linear functions exactly, passes through
// f at both ends, is C4 inside, smooths detail shorter than the knot spacing, and its derivatives
// are analytic (Piegl & Tiller, "The NURBS Book", A2.3).
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace regolith::sim::motion {

using Vector6d = Eigen::Matrix<double, 6, 1>;

class QuinticBSpline {
 public:
  static constexpr int kDegree = 5;
  /// Approximates f over [0, length] with `intervals` equal knot intervals (length > 0); the value
  /// and the first derivative at both ends are those of f.
  QuinticBSpline(double length, int intervals, const std::function<Vector6d(double)>& f);
  /// Value and first/second derivative with respect to the parameter; u is clamped to [0, length].
  void Evaluate(double u, Vector6d* value, Vector6d* d1, Vector6d* d2) const;
  double length() const { return length_; }

 private:
  double length_;
  double knot_step_;
  int intervals_;
  std::vector<double> knots_;
  std::vector<Vector6d> control_;
};

}  // namespace regolith::sim::motion
