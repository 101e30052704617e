#include "slam/metrics/pose_error.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace regolith::slam {
namespace {

double RotationAngle(const Eigen::Matrix3d& R) {
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

void CheckSameSize(size_t a, size_t b, const char* what) {
  if (a != b) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(a) +
                                " estimated vs " + std::to_string(b) + " ground-truth poses");
  }
}

}  // namespace

PoseError ComputePoseError(const Eigen::Isometry3d& T_world_est, const Eigen::Isometry3d& T_world_gt) {
  const Eigen::Isometry3d T_err = T_world_est * T_world_gt.inverse();
  PoseError e;
  e.position_m = T_err.translation().norm();
  e.z_m = std::abs(T_err.translation().z());
  e.angle_rad = RotationAngle(T_err.rotation());
  return e;
}

PoseErrorRmse ComputeRmse(const std::vector<Eigen::Isometry3d>& T_world_est,
                          const std::vector<Eigen::Isometry3d>& T_world_gt) {
  CheckSameSize(T_world_est.size(), T_world_gt.size(), "ComputeRmse");
  PoseErrorRmse r;
  r.count = static_cast<int>(T_world_est.size());
  if (r.count == 0) return r;
  for (size_t i = 0; i < T_world_est.size(); ++i) {
    const PoseError e = ComputePoseError(T_world_est[i], T_world_gt[i]);
    r.position_m += e.position_m * e.position_m;
    r.z_m += e.z_m * e.z_m;
    r.angle_rad += e.angle_rad * e.angle_rad;
  }
  r.position_m = std::sqrt(r.position_m / r.count);
  r.z_m = std::sqrt(r.z_m / r.count);
  r.angle_rad = std::sqrt(r.angle_rad / r.count);
  return r;
}

Eigen::Isometry3d AlignRigid(const std::vector<Eigen::Vector3d>& p_est,
                             const std::vector<Eigen::Vector3d>& p_gt) {
  CheckSameSize(p_est.size(), p_gt.size(), "AlignRigid");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (p_est.empty()) return T;
  Eigen::Vector3d mean_est = Eigen::Vector3d::Zero(), mean_gt = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < p_est.size(); ++i) {
    mean_est += p_est[i];
    mean_gt += p_gt[i];
  }
  mean_est /= p_est.size();
  mean_gt /= p_gt.size();
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // cross-covariance Σ (p_gt − μ_gt)(p_est − μ_est)ᵀ
  for (size_t i = 0; i < p_est.size(); ++i) H += (p_gt[i] - mean_gt) * (p_est[i] - mean_est).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) S(2, 2) = -1;  // no reflection
  const Eigen::Matrix3d R = svd.matrixU() * S * svd.matrixV().transpose();
  T.linear() = R;
  T.translation() = mean_gt - R * mean_est;
  return T;
}

double AteRmse(const std::vector<Eigen::Isometry3d>& T_world_est,
               const std::vector<Eigen::Isometry3d>& T_world_gt) {
  CheckSameSize(T_world_est.size(), T_world_gt.size(), "AteRmse");
  if (T_world_est.empty()) return 0.0;
  std::vector<Eigen::Vector3d> p_est, p_gt;
  for (size_t i = 0; i < T_world_est.size(); ++i) {
    p_est.push_back(T_world_est[i].translation());
    p_gt.push_back(T_world_gt[i].translation());
  }
  const Eigen::Isometry3d T_gt_est = AlignRigid(p_est, p_gt);
  double sum = 0.0;
  for (size_t i = 0; i < p_est.size(); ++i) sum += (T_gt_est * p_est[i] - p_gt[i]).squaredNorm();
  return std::sqrt(sum / p_est.size());
}

RpeResult Rpe(const std::vector<Eigen::Isometry3d>& T_world_est,
              const std::vector<Eigen::Isometry3d>& T_world_gt, int delta) {
  CheckSameSize(T_world_est.size(), T_world_gt.size(), "Rpe");
  if (delta < 1) throw std::invalid_argument("Rpe: delta " + std::to_string(delta) + " must be >= 1");
  RpeResult r;
  for (size_t i = 0; i + delta < T_world_est.size(); ++i) {
    const Eigen::Isometry3d d_est = T_world_est[i].inverse() * T_world_est[i + delta];
    const Eigen::Isometry3d d_gt = T_world_gt[i].inverse() * T_world_gt[i + delta];
    const Eigen::Isometry3d e = d_gt.inverse() * d_est;
    r.translation_rmse_m += e.translation().squaredNorm();
    const double a = RotationAngle(e.rotation());
    r.rotation_rmse_rad += a * a;
    ++r.count;
  }
  if (r.count > 0) {
    r.translation_rmse_m = std::sqrt(r.translation_rmse_m / r.count);
    r.rotation_rmse_rad = std::sqrt(r.rotation_rmse_rad / r.count);
  }
  return r;
}

}  // namespace regolith::slam
