#include "slam/frontend/vio/marginalization_prior.h"

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <stdexcept>

#include "slam/frontend/vio/pose_manifold.h"

namespace regolith::slam::vio {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// x ⊟ x̄ for a pose block and its 6×7 Jacobian in x (automatic differentiation).
void PoseMinus(const double* x, const double* x_bar, double* delta, double* jacobian) {
  using Jet = ceres::Jet<double, kPoseSize>;
  Jet xj[kPoseSize], xb[kPoseSize], d[kPoseTangent];
  for (int i = 0; i < kPoseSize; ++i) {
    xj[i] = Jet(x[i], i);
    xb[i] = Jet(x_bar[i]);
  }
  PosePlusMinus().Minus(xj, xb, d);
  for (int r = 0; r < kPoseTangent; ++r) {
    delta[r] = d[r].a;
    if (jacobian)
      for (int c = 0; c < kPoseSize; ++c) jacobian[r * kPoseSize + c] = d[r].v[c];
  }
}

}  // namespace

MarginalizationPrior::MarginalizationPrior(const std::vector<StateBlock>& blocks, const Eigen::MatrixXd& H,
                                           const Eigen::VectorXd& g) {
  int n = 0;
  for (const auto& b : blocks) n += b.tangent();
  if (H.rows() != n || H.cols() != n || g.size() != n)
    throw std::invalid_argument("MarginalizationPrior: H and g do not match the blocks' tangent size");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (H + H.transpose()));
  const double eps = 1e-8 * std::max(1e-12, es.eigenvalues().maxCoeff());
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (es.eigenvalues()[i] > eps) keep.push_back(i);
  Eigen::MatrixXd S(keep.size(), n);
  Eigen::VectorXd e(keep.size());
  for (size_t k = 0; k < keep.size(); ++k) {
    const double lambda = es.eigenvalues()[keep[k]];
    const Eigen::VectorXd v = es.eigenvectors().col(keep[k]);
    S.row(k) = std::sqrt(lambda) * v.transpose();
    e[k] = v.dot(g) / std::sqrt(lambda);
  }
  Init(blocks, S, e);
}

MarginalizationPrior* MarginalizationPrior::Diagonal(const std::vector<StateBlock>& blocks, const Eigen::VectorXd& sigma) {
  auto* prior = new MarginalizationPrior();
  prior->Init(blocks, sigma.cwiseInverse().asDiagonal().toDenseMatrix(), Eigen::VectorXd::Zero(sigma.size()));
  return prior;
}

void MarginalizationPrior::Init(const std::vector<StateBlock>& blocks, const Eigen::MatrixXd& S, const Eigen::VectorXd& e) {
  blocks_ = blocks;
  S_ = S;
  e_ = e;
  int n = 0;
  for (const auto& b : blocks_) {
    offsets_.push_back(n);
    n += b.tangent();
    const double* x_bar = b.linearization ? b.linearization : b.data;
    linearization_.emplace_back(x_bar, x_bar + b.ambient);
    mutable_parameter_block_sizes()->push_back(b.ambient);
  }
  if (S_.cols() != n) throw std::invalid_argument("MarginalizationPrior: S does not match the blocks' tangent size");
  set_num_residuals(static_cast<int>(S_.rows()));
}

std::vector<double*> MarginalizationPrior::BlockPointers() const {
  std::vector<double*> out;
  for (const auto& b : blocks_) out.push_back(b.data);
  return out;
}

bool MarginalizationPrior::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const int m = static_cast<int>(S_.rows());
  Eigen::VectorXd delta(S_.cols());
  std::vector<RowMajor> dminus(blocks_.size());
  for (size_t k = 0; k < blocks_.size(); ++k) {
    const StateBlock& b = blocks_[k];
    const int t = b.tangent(), off = offsets_[k];
    dminus[k] = RowMajor::Zero(t, b.ambient);
    if (b.manifold) {
      PoseMinus(parameters[k], linearization_[k].data(), delta.data() + off, dminus[k].data());
    } else {
      for (int i = 0; i < t; ++i) delta[off + i] = parameters[k][i] - linearization_[k][i];
      dminus[k].setIdentity();
    }
  }
  Eigen::Map<Eigen::VectorXd>(residuals, m) = S_ * delta + e_;
  if (!jacobians) return true;
  for (size_t k = 0; k < blocks_.size(); ++k) {
    if (!jacobians[k]) continue;
    Eigen::Map<RowMajor> J(jacobians[k], m, blocks_[k].ambient);
    J = S_.middleCols(offsets_[k], blocks_[k].tangent()) * dminus[k];
  }
  return true;
}

}  // namespace regolith::slam::vio
