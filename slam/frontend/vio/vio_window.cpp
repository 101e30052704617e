#include "slam/frontend/vio/vio_window.h"

#include <cmath>

#include <ceres/ordered_groups.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace regolith::slam::vio {
namespace {

constexpr double kOutlierChi2 = 25.0;  // 5σ on the whitened reprojection residual

void KeepFirstEstimate(WindowState* s) {
  if (s->has_first_estimate) return;
  std::copy(s->pose, s->pose + kPoseSize, s->pose_first);
  std::copy(s->speed_bias, s->speed_bias + kSpeedBiasSize, s->speed_bias_first);
  s->has_first_estimate = true;
}

bool Touches(const MarginalizationPrior& prior, const WindowState& s) {
  for (const auto& b : prior.blocks())
    if (b.data == s.pose || b.data == s.speed_bias) return true;
  return false;
}

// Copies of parameter blocks, contiguous in the order they were added (see Optimize).
class SolveBuffer {
 public:
  void Add(double* block, int size) {
    if (offset_.emplace(block, values_.size()).second) {
      blocks_.push_back({block, size});
      values_.resize(values_.size() + static_cast<size_t>(size));
    }
  }
  void CopyIn() {
    for (const auto& [block, size] : blocks_) std::copy(block, block + size, At(block));
  }
  void CopyOut() const {
    for (const auto& [block, size] : blocks_) {
      const double* copy = values_.data() + offset_.at(block);
      std::copy(copy, copy + size, block);
    }
  }
  double* At(double* block) { return values_.data() + offset_.at(block); }

 private:
  std::vector<std::pair<double*, int>> blocks_;
  std::map<const double*, size_t> offset_;  // lookup only
  std::vector<double> values_;
};

}  // namespace

VioWindow::VioWindow(const VioConfig& config, const StereoCamera& camera)
    : config_(config), camera_(camera), huber_(config.huber_sigma) {}

VioWindow::~VioWindow() = default;

void VioWindow::Reset() {
  priors_.clear();
  landmarks_.clear();
  states_.clear();
}

WindowState* VioWindow::StateAt(int64_t t_ns) const {
  for (const auto& s : states_)
    if (s->t_ns == t_ns) return s.get();
  return nullptr;
}

std::vector<StateBlock> VioWindow::StateBlocks(bool first_estimates) const {
  std::vector<StateBlock> blocks;
  for (const auto& s : states_) {
    const bool fe = first_estimates && s->has_first_estimate;
    blocks.push_back({s->pose, kPoseSize, &pose_manifold_, fe ? s->pose_first : nullptr});
    blocks.push_back({s->speed_bias, kSpeedBiasSize, nullptr, fe ? s->speed_bias_first : nullptr});
  }
  return blocks;
}

void VioWindow::Start(int64_t t_ns, const Eigen::Isometry3d& T_odom_body, const Eigen::Vector3d& velocity,
                      const Eigen::Vector3d& gyro_bias, const Eigen::Vector3d& accel_bias, const Vector15d& sigma) {
  Reset();
  auto s = std::make_unique<WindowState>();
  s->t_ns = t_ns;
  SetPose(T_odom_body, s->pose);
  Eigen::Map<Eigen::Vector3d>(s->speed_bias) = velocity;
  Eigen::Map<Eigen::Vector3d>(s->speed_bias + 3) = gyro_bias;
  Eigen::Map<Eigen::Vector3d>(s->speed_bias + 6) = accel_bias;
  KeepFirstEstimate(s.get());
  states_.push_back(std::move(s));
  priors_.emplace_back(MarginalizationPrior::Diagonal(StateBlocks(true), sigma));
}

void VioWindow::AddState(int64_t t_ns, std::shared_ptr<const ImuPreintegration> pre) {
  const WindowState& i = newest();
  const ImuDeltas d = pre->Corrected(i.gyro_bias(), i.accel_bias());
  const Eigen::Vector3d g(0, 0, -config_.imu.gravity_mps2);
  const double dt = pre->dt_s();
  const Eigen::Isometry3d T_i = i.T();
  Eigen::Isometry3d T_j = Eigen::Isometry3d::Identity();
  T_j.linear() = T_i.linear() * d.dR;
  T_j.translation() = T_i.translation() + i.velocity() * dt + 0.5 * g * dt * dt + T_i.linear() * d.dp;
  auto s = std::make_unique<WindowState>();
  s->t_ns = t_ns;
  SetPose(T_j, s->pose);
  std::copy(i.speed_bias, i.speed_bias + kSpeedBiasSize, s->speed_bias);
  Eigen::Map<Eigen::Vector3d>(s->speed_bias) = i.velocity() + g * dt + T_i.linear() * d.dv;
  s->imu_cost.reset(ImuResidual::Create(pre, config_.imu.gravity_mps2));
  s->bias_cost.reset(BiasRandomWalkResidual::Create(config_.imu, dt));
  s->imu_from_previous = std::move(pre);
  states_.push_back(std::move(s));
}

bool VioWindow::Triangulate(const WindowState& state, const Track& track, double* xyz) const {
  if (!track.has_right) return false;
  const double disparity = track.left.x - track.right.x;
  if (!(disparity > 0)) return false;
  const double z = camera_.fx * camera_.baseline_m / disparity;
  if (!(z > 0.05 && z <= config_.max_depth_m)) return false;
  const Eigen::Vector3d P_cam((track.left.x - camera_.cx) * z / camera_.fx, (track.left.y - camera_.cy) * z / camera_.fy, z);
  const Eigen::Vector3d P_odom = state.T() * (camera_.T_body_cam * P_cam);
  std::copy(P_odom.data(), P_odom.data() + 3, xyz);
  return true;
}

void VioWindow::AddObservations(const std::vector<Track>& tracks) {
  const WindowState& s = newest();
  for (const Track& t : tracks) {
    StereoObservation o{t.left.x, t.left.y, t.right.x, t.has_right};
    auto it = landmarks_.find(t.id);
    if (it == landmarks_.end()) {
      Landmark lm;
      if (!Triangulate(s, t, lm.xyz)) continue;
      it = landmarks_.emplace(t.id, std::move(lm)).first;
    }
    Observation& obs = it->second.obs[s.t_ns];
    obs.obs = o;
    const double sigma_px = std::sqrt(config_.pixel_sigma_px * config_.pixel_sigma_px +
                                      t.age * config_.pixel_sigma_growth_px * config_.pixel_sigma_growth_px);
    obs.cost.reset(StereoReprojectionResidual::Create(camera_, o, sigma_px));
  }
}

std::vector<FactorRef> VioWindow::Factors(bool only_touching_oldest) const {
  std::vector<FactorRef> factors;
  const WindowState& oldest = *states_.front();
  for (const auto& p : priors_)
    if (!only_touching_oldest || Touches(*p, oldest)) factors.push_back({p.get(), nullptr, p->BlockPointers()});
  for (size_t k = 1; k < states_.size(); ++k) {
    if (only_touching_oldest && k > 1) break;
    WindowState &a = *states_[k - 1], &b = *states_[k];
    factors.push_back({b.imu_cost.get(), nullptr, std::vector<double*>{a.pose, a.speed_bias, b.pose, b.speed_bias}});
    factors.push_back({b.bias_cost.get(), nullptr, std::vector<double*>{a.speed_bias, b.speed_bias}});
  }
  for (const auto& [id, lm] : landmarks_) {
    if (lm.obs.size() < 2) continue;  // one frame's stereo alone says nothing about the states
    if (only_touching_oldest && !lm.obs.count(oldest.t_ns)) continue;
    for (const auto& [t_ns, o] : lm.obs)
      factors.push_back({o.cost.get(), &huber_, std::vector<double*>{StateAt(t_ns)->pose, const_cast<double*>(lm.xyz)}});
  }
  return factors;
}

// Ceres orders the blocks of an elimination group by their address, and the order is the order
// of the sums in its Schur complement. Heap addresses differ from run to run whenever other
// threads allocate (rendering, SGM), so Ceres solves on a copy of the window in one buffer, in
// window order (states by time, then landmarks by track id): the same bits every run.
void VioWindow::Optimize() {
  const std::vector<StateBlock> states = StateBlocks();
  const std::vector<FactorRef> factors = Factors(false);
  SolveBuffer buffer;
  for (const StateBlock& b : states) buffer.Add(b.data, b.ambient);
  for (const FactorRef& f : factors)
    if (f.blocks.size() == 2 && f.loss) buffer.Add(f.blocks[1], 3);
  buffer.CopyIn();
  ceres::Problem::Options popt;
  popt.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  popt.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  popt.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(popt);
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (const StateBlock& b : states) {
    problem.AddParameterBlock(buffer.At(b.data), b.ambient, const_cast<ceres::Manifold*>(b.manifold));
    ordering->AddElementToGroup(buffer.At(b.data), 1);
  }
  for (const FactorRef& f : factors) {
    std::vector<double*> blocks;
    for (double* b : f.blocks) blocks.push_back(buffer.At(b));
    problem.AddResidualBlock(const_cast<ceres::CostFunction*>(f.cost), const_cast<ceres::LossFunction*>(f.loss), blocks);
    if (blocks.size() == 2 && f.loss) ordering->AddElementToGroup(blocks[1], 0);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.linear_solver_ordering = ordering;
  options.max_num_iterations = config_.max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  buffer.CopyOut();
  for (auto& s : states_) {  // keep the quaternions unit length
    Eigen::Map<Eigen::Quaterniond> q(s->pose + 3);
    q.normalize();
  }
  RemoveOutliers();
}

void VioWindow::RemoveOutliers() {
  for (auto it = landmarks_.begin(); it != landmarks_.end();) {
    Landmark& lm = it->second;
    if (lm.obs.size() >= 2) {
      for (auto o = lm.obs.begin(); o != lm.obs.end();) {
        const double* blocks[2] = {StateAt(o->first)->pose, lm.xyz};
        double r[3];
        const bool ok = o->second.cost->Evaluate(blocks, r, nullptr);
        if (!ok || r[0] * r[0] + r[1] * r[1] + r[2] * r[2] > kOutlierChi2) o = lm.obs.erase(o);
        else ++o;
      }
    }
    if (lm.obs.empty()) it = landmarks_.erase(it);
    else ++it;
  }
}

WindowCovariance VioWindow::Covariance() const {
  WindowCovariance out;
  if (states_.empty()) return out;
  std::vector<double*> lms;  // in track-id order
  for (const auto& [id, lm] : landmarks_)
    if (lm.obs.size() >= 2) lms.push_back(const_cast<double*>(lm.xyz));
  const ReducedSystem sys = LinearizeAndEliminate(Factors(false), StateBlocks(true), lms);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(sys.H);
  if (ldlt.info() != Eigen::Success) return out;
  const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(sys.H.rows(), sys.H.cols()));
  if (!cov.allFinite()) return out;
  const int on = sys.Offset(newest().pose);
  out.newest = cov.block<6, 6>(on, on);
  const int op = states_.size() >= 2 ? sys.Offset(states_[states_.size() - 2]->pose) : on;
  out.previous = cov.block<6, 6>(op, op);
  out.cross = cov.block<6, 6>(op, on);
  out.valid = true;
  return out;
}

void VioWindow::MarginalizeIfFull() {
  while (states_.size() > static_cast<size_t>(config_.window_size)) MarginalizeOldest();
}

void VioWindow::MarginalizeOldest() {
  const WindowState& oldest = *states_.front();
  const std::vector<FactorRef> factors = Factors(true);
  // The oldest state first, then every other state block the factors touch, in window order.
  std::set<const double*> touched;
  std::vector<double*> lms;  // in track-id order
  for (const FactorRef& f : factors)
    for (double* b : f.blocks) touched.insert(b);
  for (auto& s : states_)  // every state of the new prior is linearised at its first estimate from now on
    if (touched.count(s->pose) || touched.count(s->speed_bias)) KeepFirstEstimate(s.get());
  std::vector<StateBlock> blocks;
  for (const StateBlock& b : StateBlocks(true))
    if (touched.count(b.data)) blocks.push_back(b);
  for (const auto& [id, lm] : landmarks_)
    if (touched.count(lm.xyz)) lms.push_back(const_cast<double*>(lm.xyz));
  const ReducedSystem sys = LinearizeAndEliminate(factors, blocks, lms);
  const int n_marg = kPoseTangent + kSpeedBiasSize;  // the oldest pose and speed-bias lead the order
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  MarginalizeLeading(n_marg, sys.H, sys.g, &H, &g);
  const std::vector<StateBlock> kept(blocks.begin() + 2, blocks.end());
  priors_.erase(std::remove_if(priors_.begin(), priors_.end(), [&](const auto& p) { return Touches(*p, oldest); }),
                priors_.end());
  priors_.push_back(std::make_shared<MarginalizationPrior>(kept, H, g));
  for (auto it = landmarks_.begin(); it != landmarks_.end();) {
    if (it->second.obs.count(oldest.t_ns)) it = landmarks_.erase(it);
    else ++it;
  }
  states_.pop_front();
  WindowState& first = *states_.front();
  first.imu_cost.reset();
  first.bias_cost.reset();
  first.imu_from_previous.reset();
}

}  // namespace regolith::slam::vio
