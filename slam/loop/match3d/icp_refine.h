#pragma once
// ICP refinement of a hypothesis (paper §IV-A) on the per-submap ICP clouds (downsampled, with
// normals), point-to-plane or GICP, then a common evaluation: the overlap fraction (points of
// the match cloud within overlap_dist_m of the query cloud, over the smaller cloud's size) and
// the fitness (mean point-to-plane residual over the overlapping points).
//
// Covariance (se3.h convention, right perturbation ξ = [φ; ρ] of T = T_query_match): the
// point-to-plane residual of match point p against query point q with normal n is
//     r(ξ) = nᵀ(T·Exp(ξ)·p − q) ≈ r + nᵀR·(−[p]×·φ + ρ),   so  J = nᵀR·[−[p]×, I]  (1×6).
// With H = Σ JᵀJ over the overlapping points and σ² = Σ r² / (N − 6) the residual variance,
//     Σ = (H/σ² + I/σ_max²)⁻¹ + diag(floor_rad², floor_rad², floor_rad², floor_m², floor_m², floor_m²).
// σ_max = 10 (rad, m) bounds directions the geometry does not constrain (a plane); the floor
// keeps a perfect fit from claiming zero covariance, and stands for the neighbouring
// residuals being correlated (the Hessian treats them as independent).
#include <string>

#include "slam/common/se3.h"
#include "slam/loop/match3d/submap_features.h"

namespace regolith::slam {

struct IcpResult {
  bool converged = false;
  Eigen::Isometry3d T_query_match = Eigen::Isometry3d::Identity();
  double fitness_m = 0.0;    ///< mean |point-to-plane residual| over the overlap [m]
  double overlap = 0.0;      ///< overlapping fraction of the smaller cloud [-]
  int overlapping = 0;       ///< overlapping match points [-]
  int iterations = 0;        ///< ICP iterations run [-]
  Matrix6d cov = Matrix6d::Zero();  ///< Σ of T_query_match (see the header comment)
};

/// The per-submap part of ICP, computed once with the features: the kd-tree over f->icp_cloud
/// and, for GICP, PCL's per-point covariances (pcl::GeneralizedIterativeClosestPoint's own
/// computeCovariances, so a pair gives the same result as if GICP computed them itself). Each
/// pair used to rebuild both trees and both covariance sets.
void PrepareIcpSearch(SubmapFeatures* f, const Match3dConfig& config);

/// Refines T_init (T_query_match) by ICP of match.icp_cloud onto query.icp_cloud.
IcpResult RefineIcp(const SubmapFeatures& query, const SubmapFeatures& match, const Eigen::Isometry3d& T_init,
                    const Match3dConfig& config);

}  // namespace regolith::slam
