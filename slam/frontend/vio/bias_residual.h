#pragma once
// Bias random-walk residual between window states i and j, Δt apart (6 residuals):
//     r = [ (b_g,j − b_g,i) / (σ_gw·√Δt) ;  (b_a,j − b_a,i) / (σ_aw·√Δt) ]
// with the continuous random-walk densities σ_gw [rad/s²/√Hz] and σ_aw [m/s³/√Hz]: the bias
// is a Wiener process, so its change over Δt has variance σ²·Δt. Parameter blocks:
// speed-bias_i [9], speed-bias_j [9] (pose_manifold.h).
#include <ceres/autodiff_cost_function.h>

#include <algorithm>
#include <cmath>

#include "slam/frontend/vio/pose_manifold.h"
#include "slam/frontend/vio/vio_config.h"

namespace regolith::slam::vio {

class BiasRandomWalkResidual {
 public:
  BiasRandomWalkResidual(const ImuNoiseConfig& noise, double dt_s) {
    const double sqrt_dt = std::sqrt(std::max(dt_s, 1e-6));
    inv_sigma_g_ = 1.0 / (noise.gyro_random_walk * sqrt_dt);
    inv_sigma_a_ = 1.0 / (noise.accel_random_walk * sqrt_dt);
  }
  static ceres::CostFunction* Create(const ImuNoiseConfig& noise, double dt_s) {
    return new ceres::AutoDiffCostFunction<BiasRandomWalkResidual, 6, kSpeedBiasSize, kSpeedBiasSize>(
        new BiasRandomWalkResidual(noise, dt_s));
  }
  template <class T>
  bool operator()(const T* sb_i, const T* sb_j, T* residual) const {
    for (int k = 0; k < 3; ++k) {
      residual[k] = (sb_j[3 + k] - sb_i[3 + k]) * T(inv_sigma_g_);
      residual[3 + k] = (sb_j[6 + k] - sb_i[6 + k]) * T(inv_sigma_a_);
    }
    return true;
  }

 private:
  double inv_sigma_g_ = 0.0, inv_sigma_a_ = 0.0;
};

}  // namespace regolith::slam::vio
