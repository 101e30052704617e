#include "slam/frontend/vio/linear_system.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace regolith::slam::vio {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr int kMaxLandmarkNeighbourTangent = 15;  // tangent size of a state block a landmark factor meets
using LandmarkStateBlock = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxLandmarkNeighbourTangent>;

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// A landmark's rows of H: its 3×3 block, gradient and the blocks to the state blocks it meets
// (by tangent offset), so that eliminating it only touches the states that observe it. The
// state–state terms of its factors wait here too: they enter H only with the landmark's Schur
// complement. Added without it (a landmark too weakly observed to eliminate), they would act as
// a known point in the odometry frame, which observes absolute yaw and position.
struct LandmarkRows {
  struct StateTerm {
    int row = 0, col = 0;
    Eigen::MatrixXd H;
  };
  struct PoseTerm {  // a stereo factor's pose block
    int offset = 0;
    Matrix6 H;
    Vector6 g;
  };
  Eigen::Matrix3d H_ll = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g_l = Eigen::Vector3d::Zero();
  std::map<int, LandmarkStateBlock> H_lx;  ///< tangent offset of a state block → 3 × its tangent size
  std::vector<PoseTerm> pose_terms;
  std::vector<StateTerm> state_terms;
  std::vector<std::pair<int, Eigen::VectorXd>> state_gradients;
};

// One parameter block of a factor: where it sits in H (offset −1: a landmark), its tangent size,
// ∂⊞/∂δ at its linearisation point (null: Euclidean) and that point (null: the current value).
struct BlockInfo {
  int offset = -1, tangent = 3;
  const RowMajor* plus = nullptr;
  const double* linearization = nullptr;
};

// The factor's parameter blocks with each state block's linearisation point in place of its
// current value; empty when every block is linearised at its current value.
std::vector<const double*> LinearizationBlocks(const FactorRef& f, const std::vector<BlockInfo>& info) {
  if (std::none_of(info.begin(), info.end(), [](const BlockInfo& b) { return b.linearization; })) return {};
  std::vector<const double*> blocks(f.blocks.begin(), f.blocks.end());
  for (size_t k = 0; k < blocks.size(); ++k)
    if (info[k].linearization) blocks[k] = info[k].linearization;
  return blocks;
}

// Residuals at the current values into r, ambient Jacobians at the linearisation points.
bool EvaluateAt(const FactorRef& f, const std::vector<BlockInfo>& info, double* r, double** J) {
  const std::vector<const double*> lin = LinearizationBlocks(f, info);
  if (lin.empty()) return f.cost->Evaluate(f.blocks.data(), r, J);
  thread_local std::vector<double> r_lin;  // the residual at the linearisation points is not used
  r_lin.resize(f.cost->num_residuals());
  return f.cost->Evaluate(f.blocks.data(), r, nullptr) && f.cost->Evaluate(lin.data(), r_lin.data(), J);
}

// The robust loss to first order, as Ceres applies it: r and J scaled by √ρ'(‖r‖²).
double LossScale(const ceres::LossFunction* loss, double squared_norm) {
  if (!loss) return 1.0;
  double rho[3];
  loss->Evaluate(squared_norm, rho);
  return std::sqrt(std::max(rho[1], 0.0));
}

// Residuals (current values) and tangent Jacobians (linearisation points) of one factor; false if it fails.
bool EvaluateFactor(const FactorRef& f, const std::vector<BlockInfo>& info, Eigen::VectorXd* r,
                    std::vector<Eigen::MatrixXd>* J) {
  const int m = f.cost->num_residuals();
  const auto& sizes = f.cost->parameter_block_sizes();
  std::vector<RowMajor> J_amb(sizes.size());
  std::vector<double*> J_ptr(sizes.size());
  for (size_t k = 0; k < sizes.size(); ++k) {
    J_amb[k].resize(m, sizes[k]);
    J_ptr[k] = J_amb[k].data();
  }
  r->resize(m);
  if (!EvaluateAt(f, info, r->data(), J_ptr.data())) return false;
  J->resize(sizes.size());
  for (size_t k = 0; k < sizes.size(); ++k) {
    if (info[k].plus) (*J)[k] = J_amb[k] * *info[k].plus;
    else (*J)[k] = J_amb[k];
  }
  const double scale = LossScale(f.loss, r->squaredNorm());
  *r *= scale;
  for (auto& Jk : *J) Jk *= scale;
  return true;
}

// The stereo reprojection factor (3 residuals; a 7-double pose on a 6-D tangent, then a
// landmark), the bulk of every window, with fixed-size matrices: the same numbers as
// EvaluateFactor without its heap allocations.
bool IsStereoFactor(const FactorRef& f, const std::vector<BlockInfo>& info) {
  const auto& sizes = f.cost->parameter_block_sizes();
  return f.cost->num_residuals() == 3 && sizes.size() == 2 && sizes[0] == 7 && sizes[1] == 3 && info[0].offset >= 0 &&
         info[0].tangent == 6 && info[0].plus && info[1].offset < 0;
}

void AccumulateStereoFactor(const FactorRef& f, const std::vector<BlockInfo>& info, LandmarkRows* rows) {
  Eigen::Matrix<double, 3, 7, Eigen::RowMajor> J_pose_amb;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> J_point;
  Eigen::Vector3d r;
  double* J_ptr[2] = {J_pose_amb.data(), J_point.data()};
  if (!EvaluateAt(f, info, r.data(), J_ptr)) return;
  Eigen::Matrix<double, 3, 6> J_pose = J_pose_amb * info[0].plus->topLeftCorner<7, 6>();
  const double scale = LossScale(f.loss, r.squaredNorm());
  r *= scale;
  J_pose *= scale;
  J_point *= scale;
  const int o = info[0].offset;
  rows->pose_terms.push_back({o, J_pose.transpose() * J_pose, J_pose.transpose() * r});
  rows->H_ll += J_point.transpose() * J_point;
  rows->g_l += J_point.transpose() * r;
  auto [it, fresh] = rows->H_lx.try_emplace(o);
  if (fresh) it->second = LandmarkStateBlock::Zero(3, 6);
  it->second += J_point.transpose() * J_pose;
}

void AccumulateFactor(const FactorRef& f, const std::vector<BlockInfo>& info, ReducedSystem* sys,
                      const std::map<const double*, size_t>& landmark_index, std::vector<LandmarkRows>* lm) {
  Eigen::VectorXd r;
  std::vector<Eigen::MatrixXd> J;
  if (!EvaluateFactor(f, info, &r, &J)) return;
  const size_t nb = f.blocks.size();
  LandmarkRows* deferred = nullptr;  // a landmark factor's state–state terms wait for its elimination
  for (size_t a = 0; a < nb && !deferred; ++a)
    if (info[a].offset < 0) deferred = &(*lm)[landmark_index.at(f.blocks[a])];
  for (size_t a = 0; a < nb; ++a) {
    if (info[a].offset >= 0) {
      const Eigen::VectorXd g_a = J[a].transpose() * r;
      if (deferred) deferred->state_gradients.emplace_back(info[a].offset, g_a);
      else sys->g.segment(info[a].offset, info[a].tangent) += g_a;
      for (size_t b = 0; b < nb; ++b) {
        if (info[b].offset < 0) continue;
        if (deferred) deferred->state_terms.push_back({info[a].offset, info[b].offset, J[a].transpose() * J[b]});
        else sys->H.block(info[a].offset, info[b].offset, info[a].tangent, info[b].tangent) += J[a].transpose() * J[b];
      }
      continue;
    }
    LandmarkRows& rows = (*lm)[landmark_index.at(f.blocks[a])];
    rows.H_ll += J[a].transpose() * J[a];
    rows.g_l += J[a].transpose() * r;
    for (size_t b = 0; b < nb; ++b) {
      if (info[b].offset < 0) continue;
      if (info[b].tangent > kMaxLandmarkNeighbourTangent)
        throw std::logic_error("LinearizeAndEliminate: a landmark factor meets a state block of tangent size " +
                               std::to_string(info[b].tangent));
      auto [it, fresh] = rows.H_lx.try_emplace(info[b].offset);
      if (fresh) it->second = LandmarkStateBlock::Zero(3, info[b].tangent);
      it->second += J[a].transpose() * J[b];
    }
  }
}

const double* LinearizationPoint(const StateBlock& b) { return b.linearization ? b.linearization : b.data; }

// g ← g − H·(x ⊟ x_lin): the linear model's gradient at the linearisation points. Landmarks are
// linearised at their current values, so moving g after their elimination is exact.
void MoveGradientToLinearizationPoints(ReducedSystem* sys) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(sys->g.size());
  bool moved = false;
  for (size_t i = 0; i < sys->blocks.size(); ++i) {
    const StateBlock& b = sys->blocks[i];
    if (!b.linearization) continue;
    moved = true;
    double* di = d.data() + sys->offsets[i];
    if (b.manifold) {
      b.manifold->Minus(b.data, b.linearization, di);
    } else {
      for (int k = 0; k < b.ambient; ++k) di[k] = b.data[k] - b.linearization[k];
    }
  }
  if (moved) sys->g -= sys->H * d;
}

}  // namespace

int ReducedSystem::Offset(const double* data) const {
  for (size_t i = 0; i < blocks.size(); ++i)
    if (blocks[i].data == data) return offsets[i];
  return -1;
}

ReducedSystem LinearizeAndEliminate(const std::vector<FactorRef>& factors, const std::vector<StateBlock>& states,
                                    const std::vector<double*>& landmarks) {
  ReducedSystem sys;
  sys.blocks = states;
  std::map<const double*, int> index;
  std::vector<RowMajor> plus(states.size());  // ∂⊞/∂δ per state block, once (not per factor)
  int n = 0;
  for (size_t i = 0; i < states.size(); ++i) {
    sys.offsets.push_back(n);
    index[states[i].data] = static_cast<int>(i);
    n += states[i].tangent();
    if (states[i].manifold) {
      plus[i].resize(states[i].ambient, states[i].tangent());
      states[i].manifold->PlusJacobian(LinearizationPoint(states[i]), plus[i].data());
    }
  }
  sys.H = Eigen::MatrixXd::Zero(n, n);
  sys.g = Eigen::VectorXd::Zero(n);
  std::map<const double*, size_t> landmark_index;  // lookup only: the elimination follows `landmarks`
  for (size_t i = 0; i < landmarks.size(); ++i) landmark_index.emplace(landmarks[i], i);
  std::vector<LandmarkRows> lm(landmarks.size());
  std::vector<BlockInfo> info;
  for (const FactorRef& f : factors) {
    info.assign(f.blocks.size(), BlockInfo{});
    for (size_t k = 0; k < f.blocks.size(); ++k) {
      if (auto it = index.find(f.blocks[k]); it != index.end()) {
        info[k].offset = sys.offsets[it->second];
        info[k].tangent = states[it->second].tangent();
        info[k].plus = states[it->second].manifold ? &plus[it->second] : nullptr;
        info[k].linearization = states[it->second].linearization;
      } else if (!landmark_index.count(f.blocks[k])) {
        throw std::logic_error("LinearizeAndEliminate: a factor has a parameter block that is neither state nor landmark");
      }
    }
    if (IsStereoFactor(f, info)) AccumulateStereoFactor(f, info, &lm[landmark_index.at(f.blocks[1])]);
    else AccumulateFactor(f, info, &sys, landmark_index, &lm);
  }
  for (const LandmarkRows& rows : lm) {
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(rows.H_ll);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12 * std::max(1.0, ldlt.vectorD().maxCoeff()))) {
      continue;  // with its factors: an unobserved point says nothing about the states
    }
    for (const auto& t : rows.pose_terms) {
      sys.H.block<6, 6>(t.offset, t.offset) += t.H;
      sys.g.segment<6>(t.offset) += t.g;
    }
    for (const auto& t : rows.state_terms) sys.H.block(t.row, t.col, t.H.rows(), t.H.cols()) += t.H;
    for (const auto& [o, g] : rows.state_gradients) sys.g.segment(o, g.size()) += g;
    const Eigen::Vector3d Hinv_g = ldlt.solve(rows.g_l);
    for (const auto& [oa, Ba] : rows.H_lx) {
      const LandmarkStateBlock Hinv_Ba = ldlt.solve(Ba);  // H_ll⁻¹·H_la
      sys.g.segment(oa, Ba.cols()) -= Ba.transpose() * Hinv_g;
      for (const auto& [ob, Bb] : rows.H_lx) sys.H.block(ob, oa, Bb.cols(), Ba.cols()) -= Bb.transpose() * Hinv_Ba;
    }
  }
  sys.H = 0.5 * (sys.H + sys.H.transpose());
  MoveGradientToLinearizationPoints(&sys);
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
