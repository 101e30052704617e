// IMU preintegration (slam/frontend/vio) against the simulator's exact IMU and trajectory: the
// preintegrated deltas between two keyframes equal the ground-truth relative motion, the bias
// Jacobians equal finite differences, and the propagated covariance matches the scatter of
// noisy runs. The simulator is the reference, so this test lives with the harness.
#include <gtest/gtest.h>

#include <random>

#include "sim/motion/imu.h"
#include "slam/common/se3.h"
#include "slam/frontend/vio/imu_preintegration.h"
#include "slam/frontend/vio/imu_residual.h"
#include "tests/sim/motion/motion_test_util.h"

namespace regolith {
namespace {

using slam::ImuPreintegration;
using slam::ImuSample;

std::vector<ImuSample> ToSamples(const std::vector<sim::ImuMeasurement>& imu) {
  std::vector<ImuSample> out;
  for (const auto& m : imu) out.push_back({m.t_ns, m.gyro, m.accel});
  return out;
}

struct Fixture {
  terrain::Heightfield ground = sim::motion_test::MakeGround(sim::motion_test::Undulating);
  sim::Trajectory trajectory{sim::motion_test::RealisticPath(), ground};
  std::vector<ImuSample> samples;
  Fixture() {
    sim::ImuConfig config;
    config.noise = false;
    samples = ToSamples(sim::SimulateImu(trajectory, config, 3));
  }
};

// Ground-truth deltas of Forster eq. 33 between two times.
slam::ImuDeltas TrueDeltas(const sim::Trajectory& tr, int64_t t0, int64_t t1) {
  const sim::BodyState a = tr.At(t0), b = tr.At(t1);
  const double dt = 1e-9 * static_cast<double>(t1 - t0);
  const Eigen::Matrix3d Rt = a.T_world_body.linear().transpose();
  const Eigen::Vector3d g = sim::GravityWorld();
  slam::ImuDeltas d;
  d.dR = Rt * b.T_world_body.linear();
  d.dv = Rt * (b.v_world - a.v_world - g * dt);
  d.dp = Rt * (b.T_world_body.translation() - a.T_world_body.translation() - a.v_world * dt - 0.5 * g * dt * dt);
  return d;
}

TEST(VioPreintegration, NoiseFreeDeltasMatchGroundTruthBetweenKeyframes) {
  const Fixture f;
  slam::ImuNoiseConfig noise;
  // Keyframe spans 0.1–0.5 s apart, in the line, the arc and the circle (turning and driving).
  int checked = 0;
  for (double t0_s : {2.0, 9.5, 14.0, 22.0, 31.3}) {
    for (double span_s : {0.1, 0.2, 0.5}) {
      const int64_t t0 = static_cast<int64_t>(t0_s * 1e9), t1 = t0 + static_cast<int64_t>(span_s * 1e9);
      ImuPreintegration pre(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), noise);
      ASSERT_TRUE(pre.IntegrateSpan(f.samples, t0, t1));
      EXPECT_NEAR(pre.dt_s(), span_s, 1e-9);
      const slam::ImuDeltas truth = TrueDeltas(f.trajectory, t0, t1);
      const double angle_deg = slam::LogSO3(truth.dR.transpose() * pre.dR()).norm() * 180.0 / M_PI;
      EXPECT_LT((pre.dp() - truth.dp).norm(), 1e-3) << "t0 " << t0_s << " span " << span_s;
      EXPECT_LT((pre.dv() - truth.dv).norm(), 1e-3) << "t0 " << t0_s << " span " << span_s;
      EXPECT_LT(angle_deg, 0.01) << "t0 " << t0_s << " span " << span_s;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 15);
}

TEST(VioPreintegration, SpanBetweenSampleTimesInterpolatesTheEnds) {
  const Fixture f;
  const int64_t t0 = 9'502'500'000, t1 = 9'702'500'000;  // halfway between 200 Hz samples
  ImuPreintegration pre(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), slam::ImuNoiseConfig{});
  ASSERT_TRUE(pre.IntegrateSpan(f.samples, t0, t1));
  const slam::ImuDeltas truth = TrueDeltas(f.trajectory, t0, t1);
  EXPECT_NEAR(pre.dt_s(), 0.2, 1e-9);
  EXPECT_LT((pre.dp() - truth.dp).norm(), 1e-3);
  EXPECT_LT((pre.dv() - truth.dv).norm(), 1e-3);
  // Samples that do not cover the span are refused.
  ImuPreintegration out_of_range(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), slam::ImuNoiseConfig{});
  EXPECT_FALSE(out_of_range.IntegrateSpan(f.samples, f.samples.back().t_ns - 1000, f.samples.back().t_ns + 1000));
  EXPECT_EQ(out_of_range.dt_s(), 0.0);
}

TEST(VioPreintegration, BiasJacobiansMatchFiniteDifferences) {
  const Fixture f;
  const int64_t t0 = 14'000'000'000, t1 = t0 + 500'000'000;  // 0.5 s in the arc
  const Eigen::Vector3d bg(0.002, -0.001, 0.003), ba(0.05, -0.02, 0.03);
  const auto integrate = [&](const Eigen::Vector3d& g, const Eigen::Vector3d& a) {
    ImuPreintegration pre(g, a, slam::ImuNoiseConfig{});
    pre.IntegrateSpan(f.samples, t0, t1);
    return pre;
  };
  const ImuPreintegration base = integrate(bg, ba);
  const double eps = 1e-5;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k) * eps;
    const ImuPreintegration gp = integrate(bg + e, ba), gm = integrate(bg - e, ba);
    const ImuPreintegration ap = integrate(bg, ba + e), am = integrate(bg, ba - e);
    const Eigen::Vector3d dR_bg = slam::LogSO3(gm.dR().transpose() * gp.dR()) / (2 * eps);
    const auto near = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return (a - b).norm() <= 1e-4 * std::max(1.0, b.norm());
    };
    EXPECT_TRUE(near(base.J_R_bg().col(k), dR_bg)) << k << ": " << base.J_R_bg().col(k).transpose() << " vs " << dR_bg.transpose();
    EXPECT_TRUE(near(base.J_v_bg().col(k), (gp.dv() - gm.dv()) / (2 * eps))) << k;
    EXPECT_TRUE(near(base.J_p_bg().col(k), (gp.dp() - gm.dp()) / (2 * eps))) << k;
    EXPECT_TRUE(near(base.J_v_ba().col(k), (ap.dv() - am.dv()) / (2 * eps))) << k;
    EXPECT_TRUE(near(base.J_p_ba().col(k), (ap.dp() - am.dp()) / (2 * eps))) << k;
  }
  // The first-order correction for a bias change is far better than none.
  const Eigen::Vector3d dbg(1e-3, -2e-3, 1e-3), dba(0.02, 0.01, -0.03);
  const ImuPreintegration moved = integrate(bg + dbg, ba + dba);
  const slam::ImuDeltas corrected = base.Corrected(bg + dbg, ba + dba);
  EXPECT_LT((corrected.dp - moved.dp()).norm(), 0.01 * (base.dp() - moved.dp()).norm());
  EXPECT_LT((corrected.dv - moved.dv()).norm(), 0.01 * (base.dv() - moved.dv()).norm());
  EXPECT_LT(slam::LogSO3(corrected.dR.transpose() * moved.dR()).norm(),
            0.01 * slam::LogSO3(base.dR().transpose() * moved.dR()).norm());
}

TEST(VioPreintegration, CovarianceMatchesTheScatterOfNoisyRuns) {
  const Fixture f;
  slam::ImuNoiseConfig noise;
  noise.gyro_noise_density = 2e-3;
  noise.accel_noise_density = 2e-2;
  const double dt = 1.0 / 200.0;
  const int64_t t0 = 14'000'000'000, t1 = t0 + 400'000'000;
  ImuPreintegration exact(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), noise);
  ASSERT_TRUE(exact.IntegrateSpan(f.samples, t0, t1));
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01;
  const int runs = 400;
  Eigen::Matrix<double, 9, 9> scatter = Eigen::Matrix<double, 9, 9>::Zero();
  for (int r = 0; r < runs; ++r) {
    std::vector<ImuSample> noisy = f.samples;
    for (auto& s : noisy) {
      for (int k = 0; k < 3; ++k) {
        s.gyro[k] += n01(rng) * noise.gyro_noise_density / std::sqrt(dt);
        s.accel[k] += n01(rng) * noise.accel_noise_density / std::sqrt(dt);
      }
    }
    ImuPreintegration pre(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), noise);
    ASSERT_TRUE(pre.IntegrateSpan(noisy, t0, t1));
    Eigen::Matrix<double, 9, 1> e;
    e << slam::LogSO3(exact.dR().transpose() * pre.dR()), pre.dv() - exact.dv(), pre.dp() - exact.dp();
    scatter += e * e.transpose() / runs;
  }
  // Each interval's trapezoidal mean shares a draw with its neighbour, so the sum over N
  // intervals has variance (N − ½)·σ²/δt·δt², not N: the ratio is ≈ 1 for N = 80. 400 runs
  // estimate a variance to ±14 % (2σ), so every diagonal ratio must lie in [0.7, 1.4].
  for (int i = 0; i < 9; ++i) {
    const double ratio = scatter(i, i) / exact.covariance()(i, i);
    EXPECT_GT(ratio, 0.7) << "diagonal " << i << ": scatter " << scatter(i, i) << " model " << exact.covariance()(i, i);
    EXPECT_LT(ratio, 1.4) << "diagonal " << i << ": scatter " << scatter(i, i) << " model " << exact.covariance()(i, i);
  }
}

}  // namespace
}  // namespace regolith

namespace regolith {
namespace {

// The IMU residual at the exact states of two keyframes is within its noise, and it sees a
// 1 cm/s velocity error, a 0.1° attitude error and a gyro bias error.
TEST(VioImuResidual, VanishesAtTheTrueStatesAndSeesWrongOnes) {
  const Fixture f;
  const int64_t t0 = 14'000'000'000, t1 = t0 + 200'000'000;
  auto pre = std::make_shared<ImuPreintegration>(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), slam::ImuNoiseConfig{});
  ASSERT_TRUE(pre->IntegrateSpan(f.samples, t0, t1));
  const std::unique_ptr<ceres::CostFunction> cost(slam::vio::ImuResidual::Create(pre, 9.81));
  const auto state = [&](int64_t t, double* pose, double* sb) {
    const sim::BodyState s = f.trajectory.At(t);
    slam::vio::SetPose(s.T_world_body, pose);
    std::fill(sb, sb + 9, 0.0);
    std::copy(s.v_world.data(), s.v_world.data() + 3, sb);
  };
  double pi[7], si[9], pj[7], sj[9];
  state(t0, pi, si);
  state(t1, pj, sj);
  const auto norm = [&]() {
    const double* blocks[4] = {pi, si, pj, sj};
    double r[9];
    EXPECT_TRUE(cost->Evaluate(blocks, r, nullptr));
    return Eigen::Map<Eigen::Matrix<double, 9, 1>>(r).norm();
  };
  const double at_truth = norm();
  EXPECT_LT(at_truth, 1.0);
  sj[0] += 0.01;
  EXPECT_GT(norm(), 10.0 * std::max(at_truth, 0.1)) << "a 1 cm/s velocity error";
  sj[0] -= 0.01;
  double q_wrong[7];
  std::copy(pj, pj + 7, q_wrong);
  slam::vio::SetPose(slam::Oplus(slam::vio::GetPose(pj), (slam::Vector6d() << 0, 0, 0.1 * M_PI / 180, 0, 0, 0).finished()), pj);
  EXPECT_GT(norm(), 10.0 * std::max(at_truth, 0.1)) << "a 0.1° yaw error";
  std::copy(q_wrong, q_wrong + 7, pj);
  si[5] += 0.01;  // gyro bias z: 0.01 rad/s × 0.2 s = 0.11°
  EXPECT_GT(norm(), 10.0 * std::max(at_truth, 0.1)) << "a 0.01 rad/s gyro bias error";
}

}  // namespace
}  // namespace regolith
