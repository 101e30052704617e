#include "slam/metrics/pose_error.h"

#include "slam/common/se3.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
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
  Eigen::Matrix3Xd src(3, p_est.size()), dst(3, p_gt.size());
  for (size_t i = 0; i < p_est.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = p_est[i];
    dst.col(static_cast<Eigen::Index>(i)) = p_gt[i];
  }
  T.matrix() = Eigen::umeyama(src, dst, /*with_scaling=*/false);  // Horn/Umeyama, no reflection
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

namespace {

// Ground-truth path length up to every pose [m].
std::vector<double> PathLength(const std::vector<Eigen::Isometry3d>& T_world_gt) {
  std::vector<double> s(T_world_gt.size(), 0.0);
  for (size_t i = 1; i < T_world_gt.size(); ++i)
    s[i] = s[i - 1] + (T_world_gt[i].translation() - T_world_gt[i - 1].translation()).norm();
  return s;
}

// Calls pair(i, j) for every pose i and the first j whose path length from i reaches distance_m
// (poses that never reach it are left out).
template <class Pair>
void ForEachPairOverDistance(const std::vector<double>& s, double distance_m, Pair pair) {
  size_t j = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    j = std::max(j, i);
    while (j < s.size() && s[j] - s[i] < distance_m) ++j;
    if (j == s.size()) break;
    pair(i, j);
  }
}

// Adds the squared error of the relative motion i -> j (est against gt) to r's sums.
void AddRelativeError(const std::vector<Eigen::Isometry3d>& T_world_est, const std::vector<Eigen::Isometry3d>& T_world_gt,
                      size_t i, size_t j, RpeResult* r) {
  const Eigen::Isometry3d d_est = T_world_est[i].inverse() * T_world_est[j];
  const Eigen::Isometry3d d_gt = T_world_gt[i].inverse() * T_world_gt[j];
  const Eigen::Isometry3d e = d_gt.inverse() * d_est;
  r->translation_rmse_m += e.translation().squaredNorm();
  const double a = RotationAngle(e.rotation());
  r->rotation_rmse_rad += a * a;
  ++r->count;
}

// Sums of squares to root mean squares.
RpeResult FinishRpe(RpeResult r) {
  if (r.count > 0) {
    r.translation_rmse_m = std::sqrt(r.translation_rmse_m / r.count);
    r.rotation_rmse_rad = std::sqrt(r.rotation_rmse_rad / r.count);
  }
  return r;
}

}  // namespace

RpeResult Rpe(const std::vector<Eigen::Isometry3d>& T_world_est,
              const std::vector<Eigen::Isometry3d>& T_world_gt, int delta) {
  CheckSameSize(T_world_est.size(), T_world_gt.size(), "Rpe");
  if (delta < 1) throw std::invalid_argument("Rpe: delta " + std::to_string(delta) + " must be >= 1");
  RpeResult r;
  for (size_t i = 0; i + delta < T_world_est.size(); ++i) {
    AddRelativeError(T_world_est, T_world_gt, i, i + delta, &r);
  }
  return FinishRpe(r);
}

RpeResult RpeOverDistance(const std::vector<Eigen::Isometry3d>& T_world_est,
                          const std::vector<Eigen::Isometry3d>& T_world_gt, double distance_m) {
  CheckSameSize(T_world_est.size(), T_world_gt.size(), "RpeOverDistance");
  if (!(distance_m > 0.0)) throw std::invalid_argument("RpeOverDistance: distance must be > 0");
  RpeResult r;
  ForEachPairOverDistance(PathLength(T_world_gt), distance_m,
                          [&](size_t i, size_t j) { AddRelativeError(T_world_est, T_world_gt, i, j, &r); });
  return FinishRpe(r);
}

DriftResult DriftOverDistance(const std::vector<Eigen::Isometry3d>& T_world_est,
                              const std::vector<Eigen::Isometry3d>& T_world_gt, double distance_m) {
  CheckSameSize(T_world_est.size(), T_world_gt.size(), "DriftOverDistance");
  if (!(distance_m > 0.0)) throw std::invalid_argument("DriftOverDistance: distance must be > 0");
  const std::vector<double> s = PathLength(T_world_gt);
  DriftResult r;
  double sum_t = 0.0, sum_yaw = 0.0;
  ForEachPairOverDistance(s, distance_m, [&](size_t i, size_t j) {
    const Eigen::Isometry3d E = (T_world_gt[i].inverse() * T_world_gt[j]).inverse() * (T_world_est[i].inverse() * T_world_est[j]);
    const double length = s[j] - s[i];
    sum_t += E.translation().norm() / length;
    sum_yaw += std::abs(std::atan2(E.linear()(1, 0), E.linear()(0, 0))) * 180.0 / M_PI / length;
    ++r.count;
  });
  if (r.count > 0) {
    r.translation_percent = 100.0 * sum_t / r.count;
    r.yaw_deg_per_m = sum_yaw / r.count;
  }
  return r;
}

double TiltRmse(const std::vector<Eigen::Isometry3d>& T_world_est, const std::vector<Eigen::Isometry3d>& T_world_gt) {
  CheckSameSize(T_world_est.size(), T_world_gt.size(), "TiltRmse");
  if (T_world_est.empty()) return 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < T_world_est.size(); ++i) {
    const Eigen::Vector3d g_est = T_world_est[i].linear().transpose() * -Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d g_gt = T_world_gt[i].linear().transpose() * -Eigen::Vector3d::UnitZ();
    const double angle = std::atan2(g_est.cross(g_gt).norm(), g_est.dot(g_gt));
    sum += angle * angle;
  }
  return std::sqrt(sum / T_world_est.size());
}

NeesResult PoseNees(const std::vector<Eigen::Isometry3d>& T_world_est, const std::vector<Eigen::Isometry3d>& T_world_gt,
                    const std::vector<Matrix6d>& cov) {
  CheckSameSize(T_world_est.size(), T_world_gt.size(), "PoseNees");
  if (cov.size() != T_world_est.size()) {
    throw std::invalid_argument("PoseNees: " + std::to_string(T_world_est.size()) + " poses vs " +
                                std::to_string(cov.size()) + " covariances");
  }
  NeesResult r;
  for (size_t i = 0; i < T_world_est.size(); ++i) {
    if (!cov[i].allFinite()) continue;
    const Eigen::LLT<Matrix6d> llt(cov[i]);
    if (llt.info() != Eigen::Success) continue;  // Σ = 0 at the start, or not positive definite
    const Vector6d xi = Ominus(T_world_gt[i], T_world_est[i]);
    const Eigen::Vector3d phi = xi.head<3>(), rho = xi.tail<3>();
    r.mean += xi.dot(llt.solve(xi));
    r.rotation_mean += phi.dot(cov[i].topLeftCorner<3, 3>().llt().solve(phi));
    r.position_mean += rho.dot(cov[i].bottomRightCorner<3, 3>().llt().solve(rho));
    const Eigen::Matrix3d& R = T_world_est[i].linear();
    const double yaw = (R * phi).z(), yaw_var = (R * cov[i].topLeftCorner<3, 3>() * R.transpose())(2, 2);
    r.yaw_mean += yaw * yaw / yaw_var;
    ++r.count;
  }
  if (r.count) {
    r.mean /= r.count;
    r.rotation_mean /= r.count;
    r.position_mean /= r.count;
    r.yaw_mean /= r.count;
  }
  return r;
}

Eigen::Isometry3d GravityAlignedFrame(const Eigen::Isometry3d& T_world_body) {
  const Eigen::Matrix3d R = T_world_body.linear();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d x = R.col(0) - z * z.dot(R.col(0));
  if (x.norm() < 1e-6) x = R.col(1) - z * z.dot(R.col(1));
  x.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, z.cross(x), z;
  T.translation() = T_world_body.translation();
  return T;
}

}  // namespace regolith::slam
