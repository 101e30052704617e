#pragma once
// Quantiles of the χ² distribution for the gates of the 3D matcher: 6 degrees of freedom for a
// relative pose (hypotheses.h), 3 for a keypoint position (guided_correspondences.h).

namespace regolith::slam {

/// The p-quantile of χ² with 6 degrees of freedom (closed-form CDF, bisection).
double ChiSquare6Quantile(double p);
/// The p-quantile of χ² with 3 degrees of freedom (closed-form CDF, bisection).
double ChiSquare3Quantile(double p);

}  // namespace regolith::slam
