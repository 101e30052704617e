#include "slam/io/body_frame.h"

#include "slam/common/se3.h"

namespace regolith::slam::io {
namespace {

/// Rate [rad/s] in B between poses a and b: the mean over their span, that of its midpoint.
Eigen::Vector3d MeanRate(const std::vector<GroundTruthPose>& truth, size_t a, size_t b) {
  const double dt_s = 1e-9 * static_cast<double>(truth[b].t_ns - truth[a].t_ns);
  const Eigen::Matrix3d R_a_b = truth[a].T_world_body.linear().transpose() * truth[b].T_world_body.linear();
  return LogSO3(R_a_b) / dt_s;
}

/// ω_B at pose k [rad/s], in B: central differences inside, second-order one-sided at the ends
/// (the two nearest interval rates extrapolated to the end pose).
Eigen::Vector3d BodyRateAt(const std::vector<GroundTruthPose>& truth, size_t k) {
  const size_t n = truth.size();
  if (n < 2) return Eigen::Vector3d::Zero();
  if (n == 2) return MeanRate(truth, 0, 1);
  if (k == 0) return 1.5 * MeanRate(truth, 0, 1) - 0.5 * MeanRate(truth, 1, 2);
  if (k == n - 1) return 1.5 * MeanRate(truth, n - 2, n - 1) - 0.5 * MeanRate(truth, n - 3, n - 2);
  return MeanRate(truth, k - 1, k + 1);
}

bool HasVelocities(const std::vector<GroundTruthPose>& truth) {
  for (const GroundTruthPose& g : truth)
    if (!g.v_world.isZero(0.0)) return true;
  return false;
}

}  // namespace

bool IsIdentity(const Eigen::Isometry3d& T) { return T.matrix() == Eigen::Matrix4d::Identity(); }

std::vector<GroundTruthPose> GroundTruthOfImu(std::vector<GroundTruthPose> body_truth,
                                              const Eigen::Isometry3d& T_body_imu) {
  if (IsIdentity(T_body_imu)) return body_truth;
  if (HasVelocities(body_truth)) {  // before the poses move: the rates are read from B's orientations
    for (size_t k = 0; k < body_truth.size(); ++k) {
      const Eigen::Vector3d omega_body = BodyRateAt(body_truth, k);
      body_truth[k].v_world += body_truth[k].T_world_body.linear() * omega_body.cross(T_body_imu.translation());
    }
  }
  for (GroundTruthPose& g : body_truth) g.T_world_body = g.T_world_body * T_body_imu;
  return body_truth;
}

}  // namespace regolith::slam::io
