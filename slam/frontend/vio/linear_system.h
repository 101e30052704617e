#pragma once
// The Gauss–Newton linearisation of a set of Ceres residual blocks, in the tangent spaces of
// their parameter blocks, with 3-D landmark blocks eliminated by the Schur complement:
//     cost ≈ ½‖r + J·δ‖²  ⇒  H = JᵀJ,  g = Jᵀr   (δ in tangent coordinates, J = J_ambient·∂⊞/∂δ)
//     [H_xx H_xl; H_lx H_ll] → H = H_xx − H_xl·H_ll⁻¹·H_lx,  g = g_x − H_xl·H_ll⁻¹·g_l
// H_ll is block diagonal (a landmark only meets poses), so the elimination costs one 3×3 solve
// per landmark. A robust loss ρ(s) is applied as Ceres does to first order: r and J scaled by
// √ρ'(‖r‖²). Used for the marginalisation prior and for the covariance of the window states.
#include <ceres/cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>

#include <Eigen/Core>
#include <map>
#include <vector>

namespace regolith::slam::vio {

/// One residual block: its cost, optional loss and parameter blocks (not owned).
struct FactorRef {
  const ceres::CostFunction* cost = nullptr;
  const ceres::LossFunction* loss = nullptr;
  std::vector<double*> blocks;
};

/// A state (non-landmark) parameter block: its ambient size, manifold (null: Euclidean) and
/// optional first estimate, the point at which its Jacobians are evaluated (null: the current
/// value). First-estimate Jacobians keep the linearised window's unobservable directions (yaw,
/// position) unobservable (Huang, Mourikis & Roumeliotis 2010).
struct StateBlock {
  double* data = nullptr;
  int ambient = 0;
  const ceres::Manifold* manifold = nullptr;
  const double* linearization = nullptr;
  int tangent() const { return manifold ? manifold->TangentSize() : ambient; }
};

/// H and g over the state blocks, in their order, after the landmarks were eliminated.
struct ReducedSystem {
  std::vector<StateBlock> blocks;
  std::vector<int> offsets;  ///< tangent offset of each block in H
  Eigen::MatrixXd H;
  Eigen::VectorXd g;  ///< gradient at the linearisation points
  int Offset(const double* data) const;  ///< −1 when `data` is not a state block here
};

/// Linearises `factors`: residuals (and the robust loss) at the current parameter values,
/// Jacobians at each state block's linearisation point (its first estimate, else its current
/// value; landmarks at their current value). g is then moved to the linearisation points,
/// g ← g − H·(x ⊟ x_lin), so that ½δᵀHδ + gᵀδ is the cost in δ = x ⊟ x_lin. Every block of
/// every factor is one of `states` or a landmark in `landmarks` (3 doubles each); other blocks
/// throw std::logic_error. A landmark with a singular H_ll (unobserved) is skipped with all its
/// factors: their state terms without its Schur complement would fix it in the odometry frame.
/// Landmarks are eliminated in the order given, never in address order: the sums into H then
/// come out bit for bit the same whatever the heap did.
ReducedSystem LinearizeAndEliminate(const std::vector<FactorRef>& factors, const std::vector<StateBlock>& states,
                                    const std::vector<double*>& landmarks);

/// Marginalises the first `n_marg` tangent dimensions of (H, g): the Schur complement onto the rest.
void MarginalizeLeading(int n_marg, const Eigen::MatrixXd& H, const Eigen::VectorXd& g, Eigen::MatrixXd* H_kept,
                        Eigen::VectorXd* g_kept);

}  // namespace regolith::slam::vio
