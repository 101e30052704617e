#pragma once
// The prior that marginalisation leaves on the remaining window states (Schur complement, as
// in OKVIS and VINS-Mono). Marginalising x_m out of the quadratic ½δᵀHδ + gᵀδ (linear_system.h)
// gives H* = H_rr − H_rm·H_mm⁺·H_mr and g* = g_r − H_rm·H_mm⁺·g_m on the kept blocks x_r,
// linearised at x̄_r, each block's first estimate (StateBlock::linearization; its value when it
// entered its first prior). With H* = V·Λ·Vᵀ (eigenvalues ≤ ε·λmax dropped) it is the residual
//     r(x) = S·(x ⊟ x̄) + e,   S = Λ^½·Vᵀ,   e = Λ^−½·Vᵀ·g*
// so that ½‖r‖² = ½δᵀH*δ + g*ᵀδ + const. The Jacobian of x ⊟ x̄ is evaluated at x (exact for
// the Euclidean blocks, automatic differentiation for the pose ⊟): S itself at x = x̄, where
// the window's covariance and the next marginalisation linearise it (first-estimate Jacobians,
// vio_window.h). Also used for the initial state's prior: S = diag(1/σ), e = 0.
#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <vector>

#include "slam/frontend/vio/linear_system.h"

namespace regolith::slam::vio {

class MarginalizationPrior : public ceres::CostFunction {
 public:
  /// From the marginalised system over `blocks`, linearised at each block's `linearization`
  /// (its current value where that is null). Throws std::invalid_argument on size mismatch.
  MarginalizationPrior(const std::vector<StateBlock>& blocks, const Eigen::MatrixXd& H, const Eigen::VectorXd& g);
  /// A diagonal Gaussian prior (1σ per tangent dimension) at the blocks' current values.
  static MarginalizationPrior* Diagonal(const std::vector<StateBlock>& blocks, const Eigen::VectorXd& sigma);

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  const std::vector<StateBlock>& blocks() const { return blocks_; }
  std::vector<double*> BlockPointers() const;
  int rank() const { return static_cast<int>(S_.rows()); }

 private:
  MarginalizationPrior() = default;
  void Init(const std::vector<StateBlock>& blocks, const Eigen::MatrixXd& S, const Eigen::VectorXd& e);
  std::vector<StateBlock> blocks_;
  std::vector<std::vector<double>> linearization_;
  std::vector<int> offsets_;
  Eigen::MatrixXd S_;
  Eigen::VectorXd e_;
};

}  // namespace regolith::slam::vio
