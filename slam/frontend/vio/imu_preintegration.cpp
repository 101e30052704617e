#include "slam/frontend/vio/imu_preintegration.h"

#include "slam/common/se3.h"

namespace regolith::slam {
namespace {

Eigen::Vector3d Lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s) { return a + (b - a) * s; }

// The sample linearly interpolated at t_ns between two samples that bracket it.
ImuSample InterpolateSample(const ImuSample& a, const ImuSample& b, int64_t t_ns) {
  const double s = b.t_ns == a.t_ns ? 0.0 : static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  return {t_ns, Lerp(a.gyro, b.gyro, s), Lerp(a.accel, b.accel, s)};
}

}  // namespace

ImuPreintegration::ImuPreintegration(const Eigen::Vector3d& gyro_bias, const Eigen::Vector3d& accel_bias,
                                     const ImuNoiseConfig& noise)
    : bg_(gyro_bias), ba_(accel_bias), noise_(noise) {
  Reset();
}

void ImuPreintegration::Reset() {
  dt_s_ = 0.0;
  dR_.setIdentity();
  dv_.setZero();
  dp_.setZero();
  J_R_bg_.setZero();
  J_v_bg_.setZero();
  J_v_ba_.setZero();
  J_p_bg_.setZero();
  J_p_ba_.setZero();
  cov_.setZero();
}

void ImuPreintegration::Integrate(double dt_s, const Eigen::Vector3d& gyro0, const Eigen::Vector3d& accel0,
                                  const Eigen::Vector3d& gyro1, const Eigen::Vector3d& accel1) {
  if (!(dt_s > 0.0)) return;
  intervals_.push_back({dt_s, gyro0, accel0, gyro1, accel1});
  Step(intervals_.back());
}

void ImuPreintegration::Step(const Interval& in) {
  const double dt = in.dt_s;
  const Eigen::Vector3d w = 0.5 * (in.gyro0 + in.gyro1) - bg_;
  const Eigen::Vector3d a = 0.5 * (in.accel0 + in.accel1) - ba_;
  const Eigen::Matrix3d E_half = ExpSO3(0.5 * dt * w);
  const Eigen::Matrix3d E = ExpSO3(dt * w);
  const Eigen::Matrix3d Jr = LeftJacobianSO3(-dt * w);  // J_r(ω̂δt) = J_l(−ω̂δt)
  const Eigen::Matrix3d Jr_half = LeftJacobianSO3(-0.5 * dt * w);
  const Eigen::Matrix3d dR_mid = dR_ * E_half;
  const Eigen::Matrix3d J_Rm_bg = E_half.transpose() * J_R_bg_ - Jr_half * (0.5 * dt);
  const Eigen::Matrix3d a_hat = Hat(a);

  Matrix9d A = Matrix9d::Identity();
  A.block<3, 3>(0, 0) = E.transpose();
  A.block<3, 3>(3, 0) = -dR_mid * a_hat * dt;
  A.block<3, 3>(6, 0) = -0.5 * dR_mid * a_hat * dt * dt;
  A.block<3, 3>(6, 3) = Eigen::Matrix3d::Identity() * dt;
  Eigen::Matrix<double, 9, 3> Bg = Eigen::Matrix<double, 9, 3>::Zero(), Ba = Eigen::Matrix<double, 9, 3>::Zero();
  Bg.block<3, 3>(0, 0) = Jr * dt;
  Ba.block<3, 3>(3, 0) = dR_mid * dt;
  Ba.block<3, 3>(6, 0) = 0.5 * dR_mid * dt * dt;
  const double qg = noise_.gyro_noise_density * noise_.gyro_noise_density / dt;
  const double qa = noise_.accel_noise_density * noise_.accel_noise_density / dt;
  cov_ = A * cov_ * A.transpose() + qg * Bg * Bg.transpose() + qa * Ba * Ba.transpose();

  dp_ += dv_ * dt + 0.5 * dR_mid * a * dt * dt;
  dv_ += dR_mid * a * dt;
  J_p_ba_ += J_v_ba_ * dt - 0.5 * dR_mid * dt * dt;
  J_p_bg_ += J_v_bg_ * dt - 0.5 * dR_mid * a_hat * J_Rm_bg * dt * dt;
  J_v_ba_ += -dR_mid * dt;
  J_v_bg_ += -dR_mid * a_hat * J_Rm_bg * dt;
  J_R_bg_ = E.transpose() * J_R_bg_ - Jr * dt;
  dR_ = dR_ * E;
  // Keep ΔR a rotation over long spans.
  const Eigen::Quaterniond q(dR_);
  dR_ = q.normalized().toRotationMatrix();
  dt_s_ += dt;
}

bool ImuPreintegration::IntegrateSpan(const std::vector<ImuSample>& samples, int64_t t0_ns, int64_t t1_ns) {
  if (t1_ns <= t0_ns || samples.size() < 2 || samples.front().t_ns > t0_ns || samples.back().t_ns < t1_ns) return false;
  size_t k = 0;
  while (k + 1 < samples.size() && samples[k + 1].t_ns <= t0_ns) ++k;
  ImuSample prev = InterpolateSample(samples[k], samples[k + 1], t0_ns);
  for (++k; k < samples.size(); ++k) {
    const ImuSample next = samples[k].t_ns >= t1_ns ? InterpolateSample(samples[k - 1], samples[k], t1_ns) : samples[k];
    Integrate(1e-9 * static_cast<double>(next.t_ns - prev.t_ns), prev.gyro, prev.accel, next.gyro, next.accel);
    prev = next;
    if (next.t_ns >= t1_ns) break;
  }
  return true;
}

void ImuPreintegration::Repropagate(const Eigen::Vector3d& gyro_bias, const Eigen::Vector3d& accel_bias) {
  bg_ = gyro_bias;
  ba_ = accel_bias;
  Reset();
  for (const auto& in : intervals_) Step(in);
}

ImuDeltas ImuPreintegration::Corrected(const Eigen::Vector3d& gyro_bias, const Eigen::Vector3d& accel_bias) const {
  const Eigen::Vector3d dbg = gyro_bias - bg_, dba = accel_bias - ba_;
  ImuDeltas d;
  d.dR = dR_ * ExpSO3(J_R_bg_ * dbg);
  d.dv = dv_ + J_v_bg_ * dbg + J_v_ba_ * dba;
  d.dp = dp_ + J_p_bg_ * dbg + J_p_ba_ * dba;
  return d;
}

}  // namespace regolith::slam
