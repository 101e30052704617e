#include "slam/frontend/vio/linear_system.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace regolith::slam::vio {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A landmark's rows of H: its 3×3 block, gradient and the blocks to the state blocks it meets
// (by tangent offset), so that eliminating it only touches the states that observe it.
struct LandmarkRows {
  Eigen::Matrix3d H_ll = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g_l = Eigen::Vector3d::Zero();
  std::map<int, Eigen::MatrixXd> H_lx;  ///< tangent offset of a state block → 3 × its tangent size
};

// Residuals and tangent Jacobians of one factor at the current values; false if it fails.
bool EvaluateFactor(const FactorRef& f, const std::vector<int>& tangent, const std::vector<const ceres::Manifold*>& manifolds,
                    Eigen::VectorXd* r, std::vector<Eigen::MatrixXd>* J) {
  const int m = f.cost->num_residuals();
  const auto& sizes = f.cost->parameter_block_sizes();
  std::vector<RowMajor> J_amb(sizes.size());
  std::vector<double*> J_ptr(sizes.size());
  for (size_t k = 0; k < sizes.size(); ++k) {
    J_amb[k].resize(m, sizes[k]);
    J_ptr[k] = J_amb[k].data();
  }
  r->resize(m);
  if (!f.cost->Evaluate(f.blocks.data(), r->data(), J_ptr.data())) return false;
  J->resize(sizes.size());
  for (size_t k = 0; k < sizes.size(); ++k) {
    if (manifolds[k]) {
      RowMajor plus(sizes[k], tangent[k]);
      manifolds[k]->PlusJacobian(f.blocks[k], plus.data());
      (*J)[k] = J_amb[k] * plus;
    } else {
      (*J)[k] = J_amb[k];
    }
  }
  if (f.loss) {
    double rho[3];
    f.loss->Evaluate(r->squaredNorm(), rho);
    const double s = std::sqrt(std::max(rho[1], 0.0));
    *r *= s;
    for (auto& Jk : *J) Jk *= s;
  }
  return true;
}

}  // namespace

int ReducedSystem::Offset(const double* data) const {
  for (size_t i = 0; i < blocks.size(); ++i)
    if (blocks[i].data == data) return offsets[i];
  return -1;
}

ReducedSystem LinearizeAndEliminate(const std::vector<FactorRef>& factors, const std::vector<StateBlock>& states,
                                    const std::set<double*>& landmarks) {
  ReducedSystem sys;
  sys.blocks = states;
  std::map<const double*, int> index;
  int n = 0;
  for (size_t i = 0; i < states.size(); ++i) {
    sys.offsets.push_back(n);
    index[states[i].data] = static_cast<int>(i);
    n += states[i].tangent();
  }
  sys.H = Eigen::MatrixXd::Zero(n, n);
  sys.g = Eigen::VectorXd::Zero(n);
  std::map<const double*, LandmarkRows> lm;
  for (const FactorRef& f : factors) {
    const size_t nb = f.blocks.size();
    std::vector<int> tangent(nb), offset(nb, -1);
    std::vector<const ceres::Manifold*> manifolds(nb, nullptr);
    for (size_t k = 0; k < nb; ++k) {
      if (auto it = index.find(f.blocks[k]); it != index.end()) {
        tangent[k] = states[it->second].tangent();
        manifolds[k] = states[it->second].manifold;
        offset[k] = sys.offsets[it->second];
      } else if (landmarks.count(f.blocks[k])) {
        tangent[k] = 3;
      } else {
        throw std::logic_error("LinearizeAndEliminate: a factor has a parameter block that is neither state nor landmark");
      }
    }
    Eigen::VectorXd r;
    std::vector<Eigen::MatrixXd> J;
    if (!EvaluateFactor(f, tangent, manifolds, &r, &J)) continue;
    for (size_t a = 0; a < nb; ++a) {
      if (offset[a] >= 0) {
        sys.g.segment(offset[a], tangent[a]) += J[a].transpose() * r;
        for (size_t b = 0; b < nb; ++b)
          if (offset[b] >= 0) sys.H.block(offset[a], offset[b], tangent[a], tangent[b]) += J[a].transpose() * J[b];
      } else {
        LandmarkRows& rows = lm[f.blocks[a]];
        rows.H_ll += J[a].transpose() * J[a];
        rows.g_l += J[a].transpose() * r;
        for (size_t b = 0; b < nb; ++b) {
          if (offset[b] < 0) continue;
          auto [it, fresh] = rows.H_lx.try_emplace(offset[b]);
          if (fresh) it->second = Eigen::MatrixXd::Zero(3, tangent[b]);
          it->second += J[a].transpose() * J[b];
        }
      }
    }
  }
  for (auto& [ptr, rows] : lm) {
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(rows.H_ll);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12 * std::max(1.0, ldlt.vectorD().maxCoeff())))
      continue;
    const Eigen::Vector3d Hinv_g = ldlt.solve(rows.g_l);
    for (const auto& [oa, Ba] : rows.H_lx) {
      const Eigen::MatrixXd Hinv_Ba = ldlt.solve(Ba);  // H_ll⁻¹·H_la
      sys.g.segment(oa, Ba.cols()) -= Ba.transpose() * Hinv_g;
      for (const auto& [ob, Bb] : rows.H_lx) sys.H.block(ob, oa, Bb.cols(), Ba.cols()) -= Bb.transpose() * Hinv_Ba;
    }
  }
  sys.H = 0.5 * (sys.H + sys.H.transpose());
  return sys;
}

void MarginalizeLeading(int n_marg, const Eigen::MatrixXd& H, const Eigen::VectorXd& g, Eigen::MatrixXd* H_kept,
                        Eigen::VectorXd* g_kept) {
  const int n = static_cast<int>(H.rows()), k = n - n_marg;
  const Eigen::MatrixXd Hmm = 0.5 * (H.topLeftCorner(n_marg, n_marg) + H.topLeftCorner(n_marg, n_marg).transpose());
  // Pseudo-inverse through the eigen decomposition: directions the factors do not constrain
  // carry no information into the prior.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hmm);
  const double eps = 1e-8 * std::max(1e-12, es.eigenvalues().maxCoeff());
  Eigen::VectorXd inv = es.eigenvalues();
  for (int i = 0; i < inv.size(); ++i) inv[i] = inv[i] > eps ? 1.0 / inv[i] : 0.0;
  const Eigen::MatrixXd Hmm_inv = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
  const Eigen::MatrixXd Hrm = H.bottomLeftCorner(k, n_marg);
  *H_kept = H.bottomRightCorner(k, k) - Hrm * Hmm_inv * Hrm.transpose();
  *H_kept = 0.5 * (*H_kept + H_kept->transpose());
  *g_kept = g.tail(k) - Hrm * Hmm_inv * g.head(n_marg);
}

}  // namespace regolith::slam::vio
