#include "slam/loop/matchkf/keyframe_pose.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace regolith::slam {
namespace {

// Reprojection residual of a k0 point in k1 under the pose T0 ⊞ ξ, ξ = [φ; ρ]:
//
//     p₁ = R₀ (Exp(φ) X₀ + ρ) + t₀,     r = W (π_K(p₁) − u₁),   WᵀW = Σ_u⁻¹,
//
// Σ_u = σ_px² I + J Σ_X Jᵀ: the feature's pixel noise in k1 plus the stereo error of X₀ (its
// depth σ_z = c·z² along the ray, and its own pixel σ across it, c = σ_d/(f·b)) carried into
// k1's image by J = ∂π/∂p₁ · R₀, taken at T0 (the weight does not change during the solve).
// Without it the far points, whose depth is the least certain, weigh as much as the near ones
// and the covariance is over-confident.
//
// The chart T0 ⊞ ξ = T0 · (Exp(φ), ρ) agrees with the right perturbation T0·Exp(ξ) of se3.h to
// first order (J_l(φ)ρ = ρ + O(|φ||ρ|)), so the covariance of ξ taken at ξ = 0 is the se3.h
// covariance of the pose.
struct ReprojectionResidual {
  Eigen::Matrix3d R0;
  Eigen::Vector3d t0, X0;
  Eigen::Vector2d uv;
  Eigen::Matrix3d K;
  Eigen::Matrix2d W;  ///< square-root information of the pixel residual [1/px]
  template <class T>
  bool operator()(const T* xi, T* residual) const {
    const T X[3] = {T(X0.x()), T(X0.y()), T(X0.z())};
    T q[3];
    ceres::AngleAxisRotatePoint(xi, X, q);
    for (int i = 0; i < 3; ++i) q[i] += xi[3 + i];
    T p[3];
    for (int r = 0; r < 3; ++r) p[r] = T(R0(r, 0)) * q[0] + T(R0(r, 1)) * q[1] + T(R0(r, 2)) * q[2] + T(t0(r));
    if (p[2] <= T(1e-6)) p[2] = T(1e-6);  // behind the camera: a large, finite residual
    const T e0 = T(K(0, 0)) * p[0] / p[2] + T(K(0, 2)) - T(uv.x());
    const T e1 = T(K(1, 1)) * p[1] / p[2] + T(K(1, 2)) - T(uv.y());
    residual[0] = T(W(0, 0)) * e0 + T(W(0, 1)) * e1;
    residual[1] = T(W(1, 0)) * e0 + T(W(1, 1)) * e1;
    return true;
  }
};

Eigen::Isometry3d ApplyChart(const Eigen::Isometry3d& T0, const double* xi) {
  Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
  d.linear() = ExpSO3(Eigen::Vector3d(xi[0], xi[1], xi[2]));
  d.translation() = Eigen::Vector3d(xi[3], xi[4], xi[5]);
  return T0 * d;
}

// W of the residual above for X₀ under T0 (see there); c = depth_noise_per_m.
Eigen::Matrix2d ResidualWeight(const Eigen::Vector3d& X0, const Eigen::Isometry3d& T0, const Eigen::Matrix3d& K,
                               double pixel_sigma_px, double depth_noise_per_m) {
  Eigen::Matrix2d cov_u = pixel_sigma_px * pixel_sigma_px * Eigen::Matrix2d::Identity();
  const Eigen::Vector3d p1 = T0 * X0;
  if (depth_noise_per_m > 0.0 && X0.z() > 0.0 && p1.z() > 1e-6) {
    const double z0 = X0.z();
    const Eigen::Vector3d ray = X0 / z0;  // ∂X₀/∂z₀
    const double sigma_z = depth_noise_per_m * z0 * z0;
    const double sigma_lateral = pixel_sigma_px * z0 / K(0, 0);
    Eigen::Matrix3d cov_X = sigma_z * sigma_z * ray * ray.transpose();
    cov_X(0, 0) += sigma_lateral * sigma_lateral;
    cov_X(1, 1) += sigma_lateral * sigma_lateral;
    Eigen::Matrix<double, 2, 3> J_pi;
    J_pi << K(0, 0) / p1.z(), 0.0, -K(0, 0) * p1.x() / (p1.z() * p1.z()),
            0.0, K(1, 1) / p1.z(), -K(1, 1) * p1.y() / (p1.z() * p1.z());
    const Eigen::Matrix<double, 2, 3> J = J_pi * T0.linear();
    cov_u += J * cov_X * J.transpose();
  }
  const Eigen::Matrix2d L = Eigen::LLT<Eigen::Matrix2d>(cov_u).matrixL();
  return L.inverse();  // (L⁻¹)ᵀ L⁻¹ = Σ_u⁻¹
}

void AddResiduals(const std::vector<Correspondence>& pairs, const std::vector<int>& use, const Eigen::Matrix3d& K,
                  const Eigen::Isometry3d& T0, const MatchKfConfig& config, double depth_noise_per_m, double* xi,
                  ceres::Problem* problem) {
  for (int i : use) {
    const Correspondence& c = pairs[static_cast<size_t>(i)];
    const Eigen::Matrix2d W = ResidualWeight(c.p_k0, T0, K, config.pixel_sigma_px, depth_noise_per_m);
    auto* cost = new ceres::AutoDiffCostFunction<ReprojectionResidual, 2, 6>(
        new ReprojectionResidual{T0.linear(), T0.translation(), c.p_k0, c.uv_k1, K, W});
    problem->AddResidualBlock(cost, new ceres::CauchyLoss(config.cauchy_scale), xi);
  }
}

}  // namespace

PnpResult SolvePnpRansac(const std::vector<Correspondence>& pairs, const Eigen::Matrix3d& K,
                         const MatchKfConfig& config) {
  PnpResult out;
  if (pairs.size() < 4) return out;  // P3P needs a fourth point to pick among its solutions
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (const Correspondence& c : pairs) {
    object.emplace_back(c.p_k0.x(), c.p_k0.y(), c.p_k0.z());
    image.emplace_back(c.uv_k1.x(), c.uv_k1.y());
  }
  cv::Mat K_cv, rvec, tvec;
  cv::eigen2cv(K, K_cv);
  const int flags = config.pnp_method == "p3p" ? cv::SOLVEPNP_P3P : cv::SOLVEPNP_AP3P;
  out.ok = cv::solvePnPRansac(object, image, K_cv, cv::noArray(), rvec, tvec, false, config.ransac_iterations,
                              static_cast<float>(config.ransac_reprojection_px), config.ransac_confidence,
                              out.inliers, flags);
  if (!out.ok) return out;
  cv::Mat R_cv;
  cv::Rodrigues(rvec, R_cv);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  cv::cv2eigen(R_cv, R);
  cv::cv2eigen(tvec, t);
  out.T_k1_k0.linear() = R;
  out.T_k1_k0.translation() = t;
  out.ok = R.allFinite() && t.allFinite();
  return out;
}

std::vector<int> DepthCoherent(const std::vector<Correspondence>& pairs, const std::vector<int>& inliers,
                               const Eigen::Isometry3d& T_k1_k0, double tolerance_m) {
  std::vector<int> coherent;
  const Eigen::RowVector3d R3 = T_k1_k0.linear().row(2);
  const double t_z = T_k1_k0.translation().z();
  for (int i : inliers) {
    const Correspondence& c = pairs[static_cast<size_t>(i)];
    if (std::abs(c.p_k1.z() - (R3.dot(c.p_k0) + t_z)) < tolerance_m) coherent.push_back(i);
  }
  return coherent;
}

RefineResult RefinePose(const std::vector<Correspondence>& pairs, const std::vector<int>& use,
                        const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_init, const MatchKfConfig& config,
                        double depth_noise_per_m) {
  RefineResult out;
  double xi[6] = {0, 0, 0, 0, 0, 0};
  ceres::Problem problem;
  AddResiduals(pairs, use, K, T_init, config, depth_noise_per_m, xi, &problem);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = config.refine_iterations;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (summary.termination_type != ceres::CONVERGENCE) {
    out.why = summary.message;
    return out;
  }
  out.T_k1_k0 = ApplyChart(T_init, xi);
  // The marginal at the solution: the same cost re-linearised at ξ = 0 around the refined pose.
  double xi0[6] = {0, 0, 0, 0, 0, 0};
  ceres::Problem at_solution;
  AddResiduals(pairs, use, K, out.T_k1_k0, config, depth_noise_per_m, xi0, &at_solution);
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(cov_options);
  const std::vector<std::pair<const double*, const double*>> blocks{{xi0, xi0}};
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> cov;
  if (!covariance.Compute(blocks, &at_solution) || !covariance.GetCovarianceBlock(xi0, xi0, cov.data())) {
    out.why = "covariance is rank deficient";
    return out;
  }
  out.cov = cov;
  out.converged = out.cov.allFinite();
  if (!out.converged) out.why = "covariance is not finite";
  return out;
}

KeyframePoseResult EstimateKeyframePose(const std::vector<Correspondence>& pairs, const Eigen::Matrix3d& K,
                                        const MatchKfConfig& config, double depth_noise_per_m) {
  KeyframePoseResult out;
  out.matches = static_cast<int>(pairs.size());
  if (out.matches < std::max(4, config.min_matches)) {
    out.reason = "too_few_matches";
    return out;
  }
  const PnpResult pnp = SolvePnpRansac(pairs, K, config);
  out.inliers = pnp.ok ? static_cast<int>(pnp.inliers.size()) : 0;
  if (!pnp.ok || out.inliers < config.min_inlier_ratio * out.matches) {
    out.reason = "pnp_inliers";
    return out;
  }
  const std::vector<int> coherent = DepthCoherent(pairs, pnp.inliers, pnp.T_k1_k0, config.depth_tolerance_m);
  out.coherent = static_cast<int>(coherent.size());
  if (out.coherent < config.min_depth_coherent_ratio * out.inliers || out.coherent < 4) {
    out.reason = "depth_coherence";
    return out;
  }
  const RefineResult refined = RefinePose(pairs, coherent, K, pnp.T_k1_k0, config, depth_noise_per_m);
  if (!refined.converged) {
    out.reason = "refinement_not_converged";
    return out;
  }
  out.accepted = true;
  out.coherent_pairs = coherent;
  out.T_k1_k0 = refined.T_k1_k0;
  out.cov = refined.cov;
  return out;
}

}  // namespace regolith::slam
