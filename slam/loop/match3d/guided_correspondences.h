#pragma once
// CSHOT correspondences guided by the relative-pose prior (`match3d.guided`). The plain search
// (correspondences.h) takes each query keypoint's nearest descriptor among all the match
// submap's; on rock fields whose CSHOT descriptors look alike most of those are wrong (2–4 %
// right on the full-size lab pairs), so Hough3D finds no cluster or a wrong one. Here the
// nearest descriptor is taken only among the match keypoints that the prior can put near the
// query keypoint: with p' = T·p_m and S_m = J_m Σ J_mᵀ + σ²I (J_m = ∂(T·Exp(ξ)·p_m)/∂ξ =
// R·[−[p_m]×, I] in the right perturbation of se3.h, σ = hypothesis_sigma_m),
//   (x_q − p')ᵀ S_m⁻¹ (x_q − p') ≤ χ²₃(prior_quantile).
// A hypothesis outside the prior's gate is rejected anyway (hypotheses.h), so the correspondences
// dropped here are those that could only have voted for rejected hypotheses, up to the
// difference between a per-point and a 6-dof gate.
#include "slam/common/se3.h"
#include "slam/loop/match3d/chi_square.h"
#include "slam/loop/match3d/correspondences.h"

namespace regolith::slam {

/// Nearest descriptor within the prior's gate, below max_descriptor_dist2; `nearest` as in
/// MatchDescriptors (−1 where the gate holds no keypoint).
DescriptorMatches MatchDescriptorsGuided(const SubmapFeatures& query, const SubmapFeatures& match,
                                         const UncertainPose& prior, const Match3dConfig& config);

/// Covariance [m²] of T·p_match under the prior (first order, right perturbation): J Σ Jᵀ with
/// J = R·[−[p]×, I]. The gate adds hypothesis_sigma_m² on the diagonal.
Eigen::Matrix3d PointCovarianceUnderPrior(const UncertainPose& prior, const Eigen::Vector3d& p_match);

}  // namespace regolith::slam
