// The quintic B-spline: exact for linear functions, exact ends, derivatives consistent.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/motion/bspline.h"

namespace regolith::sim::motion {
namespace {

using Spline = QuinticBSpline<3>;

TEST(QuinticBSpline, ReproducesLinearFunctionsExactly) {
  const auto f = [](double u) { return Eigen::Vector3d(2.0 * u - 1.0, -0.5 * u, 3.0); };
  const Spline spline(4.0, 17, f);
  for (double u = 0.0; u <= 4.0; u += 0.173) {
    Eigen::Vector3d v, d1, d2, d3;
    spline.Evaluate(u, &v, &d1, &d2, &d3);
    EXPECT_LT((v - f(u)).norm(), 1e-12) << "u " << u;
    EXPECT_LT((d1 - Eigen::Vector3d(2.0, -0.5, 0.0)).norm(), 1e-10) << "u " << u;
    EXPECT_LT(d2.norm(), 1e-8) << "u " << u;
    EXPECT_LT(d3.norm(), 1e-6) << "u " << u;
  }
}

TEST(QuinticBSpline, SmoothFunctionWithinSmoothingErrorAndExactEnds) {
  const auto f = [](double u) { return Eigen::Vector3d(std::sin(u), std::cos(2.0 * u), u * u); };
  SplineOptions options;
  options.exact_end_slopes = true;
  const double h = 0.05;
  const Spline spline(3.0, 60, f, options);
  Eigen::Vector3d v0, d0, v1, d1;
  spline.Evaluate(0.0, &v0, &d0, nullptr);
  spline.Evaluate(3.0, &v1, &d1, nullptr);
  EXPECT_LT((v0 - f(0.0)).norm(), 1e-12);
  EXPECT_LT((v1 - f(3.0)).norm(), 1e-12);
  EXPECT_LT((d0 - Eigen::Vector3d(1.0, 0.0, 0.0)).norm(), 1e-6) << "exact start slope";
  EXPECT_LT((d1 - Eigen::Vector3d(std::cos(3.0), -2.0 * std::sin(6.0), 6.0)).norm(), 1e-5) << "exact end slope";
  for (double u = 0.01; u < 3.0; u += 0.0731) {
    Eigen::Vector3d v, g1, g2, vm, vp, gm, gp;
    spline.Evaluate(u, &v, &g1, &g2);
    // Schoenberg's leading error is the quintic B-spline's variance (h²/2) times f''/2.
    const Eigen::Vector3d f2(-std::sin(u), -4.0 * std::cos(2.0 * u), 2.0);
    if (u > 0.3 && u < 2.7) {
      EXPECT_LT((v - f(u) - 0.25 * h * h * f2).norm(), 1e-4) << "interior, u " << u;
    }
    EXPECT_LT((v - f(u)).norm(), 0.25 * h * h * f2.norm() + 1e-4) << "u " << u;
    spline.Evaluate(u - 1e-5, &vm, &gm, nullptr);
    spline.Evaluate(u + 1e-5, &vp, &gp, nullptr);
    EXPECT_LT(((vp - vm) / 2e-5 - g1).norm(), 1e-6) << "first derivative, u " << u;
    EXPECT_LT(((gp - gm) / 2e-5 - g2).norm(), 1e-5) << "second derivative, u " << u;
  }
}

}  // namespace
}  // namespace regolith::sim::motion
