#pragma once
// Paper §IV-B steps 4–6: the relative pose T_k1_k0 of two keyframes from matched features with
// depth: P3P in RANSAC (3D points of k0, pixels of k1), the depth-coherence check, and a
// Gauss–Newton refinement with a Cauchy loss whose marginal gives the 6×6 covariance.
#include <string>
#include <vector>

#include "slam/common/se3.h"
#include "slam/loop/matchkf/keyframe_matching.h"
#include "slam/loop/matchkf/matchkf_config.h"

namespace regolith::slam {

struct PnpResult {
  bool ok = false;                                           ///< RANSAC found a pose
  Eigen::Isometry3d T_k1_k0 = Eigen::Isometry3d::Identity();  ///< maps k0 points into k1
  std::vector<int> inliers;                                  ///< indices into the correspondences
};

/// Step 4: OpenCV solvePnPRansac with P3P or AP3P (config.pnp_method); needs ≥ 4 pairs.
PnpResult SolvePnpRansac(const std::vector<Correspondence>& pairs, const Eigen::Matrix3d& K,
                         const MatchKfConfig& config);

/// Step 5, Eq. |z₁ − (R₃·X₀ + t_z)| < tolerance: the `inliers` whose depth in k1 agrees with
/// their k0 point moved by T_k1_k0.
std::vector<int> DepthCoherent(const std::vector<Correspondence>& pairs, const std::vector<int>& inliers,
                               const Eigen::Isometry3d& T_k1_k0, double tolerance_m);

struct RefineResult {
  bool converged = false;
  std::string why;                                           ///< when not converged
  Eigen::Isometry3d T_k1_k0 = Eigen::Isometry3d::Identity();
  Matrix6d cov = Matrix6d::Zero();  ///< Σ of ξ in T_k1_k0·Exp(ξ) [rotation, translation] (se3.h)
};

/// Step 6: minimises Σ ρ(‖W(π(K, T·X₀) − u₁)‖²) over the `use` pairs with ρ the Cauchy loss,
/// from `T_init`; the covariance is ceres::Covariance at the solution. W whitens the pixel noise
/// σ_px plus X₀'s stereo error carried into k1's image: depth σ_z = depth_noise_per_m·z²
/// (= σ_d/(f·b) of k0's stereo; 0 takes the depths as exact).
RefineResult RefinePose(const std::vector<Correspondence>& pairs, const std::vector<int>& use,
                        const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_init, const MatchKfConfig& config,
                        double depth_noise_per_m = 0.0);

/// Steps 4–6 in order. `reason` is one of too_few_matches, pnp_inliers, depth_coherence,
/// refinement_not_converged, or empty when the pose is accepted.
struct KeyframePoseResult {
  bool accepted = false;
  std::string reason;
  Eigen::Isometry3d T_k1_k0 = Eigen::Isometry3d::Identity();
  Matrix6d cov = Matrix6d::Zero();
  int matches = 0;   ///< pairs with depth in both [-]
  int inliers = 0;   ///< RANSAC inliers [-]
  int coherent = 0;  ///< inliers passing the depth check [-]
  std::vector<int> coherent_pairs;  ///< indices into the pairs of those inliers
};
KeyframePoseResult EstimateKeyframePose(const std::vector<Correspondence>& pairs, const Eigen::Matrix3d& K,
                                        const MatchKfConfig& config, double depth_noise_per_m = 0.0);

}  // namespace regolith::slam
