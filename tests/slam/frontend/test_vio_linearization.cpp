// The VIO window's linearisation (linear_system.h) must not invent information on what the
// measurements leave unobservable: first-estimate Jacobians (Jacobians at a block's first
// estimate, residuals at its current value, the gradient moved to the first estimate) keep a
// marginalisation prior and the factors added after it in agreement on the gauge, and a
// landmark that cannot be eliminated takes its factors with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <ceres/autodiff_cost_function.h>
#include <memory>
#include <set>

#include "slam/common/se3.h"
#include "slam/frontend/vio/linear_system.h"
#include "slam/frontend/vio/marginalization_prior.h"
#include "slam/frontend/vio/pose_manifold.h"
#include "slam/frontend/vio/reprojection_residual.h"

namespace regolith::slam::vio {
namespace {

using Pose = std::array<double, kPoseSize>;

Pose ToPose(const Eigen::Isometry3d& T) {
  Pose p;
  SetPose(T, p.data());
  return p;
}

// A nonlinear factor on a 3-vector: r = (sin x0 + x1², x0·x2, exp(x2)).
struct Curved {
  template <class T>
  bool operator()(const T* x, T* r) const {
    r[0] = sin(x[0]) + x[1] * x[1];
    r[1] = x[0] * x[2];
    r[2] = exp(x[2]);
    return true;
  }
};

// A factor on a pose's 7 doubles, nonlinear in the rotation: r = R·a + t.
struct PosePoint {
  template <class T>
  bool operator()(const T* x, T* r) const {
    const Eigen::Quaternion<T> q(x[6], x[3], x[4], x[5]);
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(r);
    out = q * Eigen::Matrix<T, 3, 1>(T(0.5), T(-1.0), T(2.0)) + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(x);
    return true;
  }
};

TEST(VioFirstEstimates, JacobiansAtTheFirstEstimateResidualsAtTheCurrentValueGradientMoved) {
  Eigen::Vector3d x(0.4, -0.3, 0.2), x_first(0.1, 0.2, -0.1);
  const PoseManifold manifold;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = ExpSO3(Eigen::Vector3d(0.2, -0.1, 0.9));
  T.translation() = Eigen::Vector3d(1.0, 2.0, 0.5);
  Pose pose = ToPose(T);
  const Pose pose_first = ToPose(T * ExpSE3((Vector6d() << 0.05, -0.03, 0.2, 0.1, -0.2, 0.05).finished()));
  ceres::AutoDiffCostFunction<Curved, 3, 3> curved(new Curved);
  ceres::AutoDiffCostFunction<PosePoint, 3, kPoseSize> pose_point(new PosePoint);
  const std::vector<FactorRef> factors = {{&curved, nullptr, {x.data()}}, {&pose_point, nullptr, {pose.data()}}};
  const std::vector<StateBlock> states = {{x.data(), 3, nullptr, x_first.data()},
                                          {pose.data(), kPoseSize, &manifold, pose_first.data()}};
  const ReducedSystem sys = LinearizeAndEliminate(factors, states, {});

  // By hand: J at the first estimates (tangent), r at the current values, g = Jᵀr − H·(x ⊟ x_first).
  Eigen::Matrix<double, 6, 9> J = Eigen::Matrix<double, 6, 9>::Zero();
  Eigen::Matrix<double, 6, 1> r;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> J_x;
  Eigen::Matrix<double, 3, kPoseSize, Eigen::RowMajor> J_pose_amb;
  Eigen::Matrix<double, kPoseSize, kPoseTangent, Eigen::RowMajor> plus;
  double* jx[1] = {J_x.data()};
  double* jp[1] = {J_pose_amb.data()};
  const double* at_first_x[1] = {x_first.data()};
  const double* at_first_pose[1] = {pose_first.data()};
  const double* at_x[1] = {x.data()};
  const double* at_pose[1] = {pose.data()};
  Eigen::Vector3d unused;
  ASSERT_TRUE(curved.Evaluate(at_first_x, unused.data(), jx));
  ASSERT_TRUE(pose_point.Evaluate(at_first_pose, unused.data(), jp));
  ASSERT_TRUE(manifold.PlusJacobian(pose_first.data(), plus.data()));
  ASSERT_TRUE(curved.Evaluate(at_x, r.data(), nullptr));
  ASSERT_TRUE(pose_point.Evaluate(at_pose, r.data() + 3, nullptr));
  J.block<3, 3>(0, 0) = J_x;
  J.block<3, 6>(3, 3) = J_pose_amb * plus;
  Eigen::Matrix<double, 9, 1> d;
  d.head<3>() = x - x_first;
  ASSERT_TRUE(manifold.Minus(pose.data(), pose_first.data(), d.data() + 3));
  const Eigen::MatrixXd H = J.transpose() * J;
  const Eigen::VectorXd g = J.transpose() * r - H * d;
  EXPECT_LT((sys.H - H).norm(), 1e-12 * H.norm()) << sys.H << "\nvs\n" << H;
  EXPECT_LT((sys.g - g).norm(), 1e-12 * g.norm()) << sys.g.transpose() << "\nvs\n" << g.transpose();

  // Without first estimates it is the plain linearisation at the current values.
  const std::vector<StateBlock> current = {{x.data(), 3, nullptr}, {pose.data(), kPoseSize, &manifold}};
  const ReducedSystem plain = LinearizeAndEliminate(factors, current, {});
  EXPECT_GT((plain.H - H).norm(), 1e-3 * H.norm());
}

// Three camera poses and stereo landmarks: poses 0–2 see landmarks A, poses 1–2 also see B.
struct StereoWindow {
  StereoCamera cam;
  std::array<Pose, 3> poses;
  std::vector<Eigen::Vector3d> A, B;
  std::vector<std::unique_ptr<ceres::CostFunction>> owned;
  ceres::HuberLoss huber{3.0};

  StereoWindow() {
    cam.fx = cam.fy = 290;
    cam.cx = 171.5;
    cam.cy = 127.5;
    cam.baseline_m = 0.09;
    cam.T_body_cam.linear() = ExpSO3(Eigen::Vector3d(-1.2, 0.0, -1.57));
    std::array<Eigen::Isometry3d, 3> T;
    for (int k = 0; k < 3; ++k) {
      T[k] = Eigen::Isometry3d::Identity();
      T[k].linear() = ExpSO3(Eigen::Vector3d(0.0, 0.0, 0.4 + 0.1 * k));
      T[k].translation() = Eigen::Vector3d(1.0 + 0.3 * k, -2.0 + 0.1 * k, 0.5);
      poses[k] = ToPose(T[k]);
    }
    const Eigen::Isometry3d T_odom_cam0 = T[0] * cam.T_body_cam;
    for (int i = 0; i < 8; ++i) {
      A.push_back(T_odom_cam0 * Eigen::Vector3d(-0.9 + 0.25 * i, 0.3 * ((i % 3) - 1), 2.5 + 0.3 * i));
      B.push_back(T_odom_cam0 * Eigen::Vector3d(-0.7 + 0.2 * i, -0.2 * (i % 2), 3.0 + 0.2 * i));
    }
  }

  // Stereo observations of `points` from pose k, each a little off the exact projection.
  void Observe(int k, std::vector<Eigen::Vector3d>& points, std::vector<FactorRef>* factors) {
    const Eigen::Isometry3d T_odom_cam = GetPose(poses[k].data()) * cam.T_body_cam;
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d P = T_odom_cam.inverse() * points[i];
      StereoObservation o{cam.fx * P.x() / P.z() + cam.cx + 0.2 * std::sin(3.0 * i + k),
                          cam.fy * P.y() / P.z() + cam.cy - 0.1 * std::cos(2.0 * i + k),
                          cam.fx * (P.x() - cam.baseline_m) / P.z() + cam.cx + 0.1, true};
      owned.emplace_back(StereoReprojectionResidual::Create(cam, o, 0.5));
      factors->push_back({owned.back().get(), &huber, {poses[k].data(), points[i].data()}});
    }
  }
};

// A global motion of the odometry frame, at the given pose values, as tangent directions of the
// poses (right perturbation [φ, ρ]): translation t, or rotation about z through the origin.
Eigen::VectorXd GaugeDirection(const std::vector<const double*>& at, bool rotation) {
  Eigen::VectorXd n(6 * at.size());
  for (size_t k = 0; k < at.size(); ++k) {
    const Eigen::Isometry3d T = GetPose(at[k]);
    const Eigen::Matrix3d Rt = T.linear().transpose();
    if (rotation) {  // T ← Exp([z]×)·T: φ = Rᵀz, ρ = Rᵀ(z × t)
      n.segment<3>(6 * k) = Rt * Eigen::Vector3d::UnitZ();
      n.segment<3>(6 * k + 3) = Rt * Eigen::Vector3d::UnitZ().cross(T.translation());
    } else {
      n.segment<3>(6 * k).setZero();
      n.segment<3>(6 * k + 3) = Rt * Eigen::Vector3d(0.6, -0.3, 0.2);
    }
  }
  return n;
}

TEST(VioFirstEstimates, PriorAndLaterFactorsKeepTheGaugeUnobservableOnlyWithFirstEstimates) {
  StereoWindow w;
  const PoseManifold manifold;
  // Marginalise pose 0 with the landmarks A it sees: a prior on poses 1 and 2, linearised at
  // their values now, which become their first estimates.
  std::vector<FactorRef> touching;
  for (int k = 0; k < 3; ++k) w.Observe(k, w.A, &touching);
  const std::vector<StateBlock> all = {{w.poses[0].data(), kPoseSize, &manifold},
                                       {w.poses[1].data(), kPoseSize, &manifold},
                                       {w.poses[2].data(), kPoseSize, &manifold}};
  std::vector<double*> lm_A;
  for (auto& P : w.A) lm_A.push_back(P.data());
  const ReducedSystem sys = LinearizeAndEliminate(touching, all, lm_A);
  Eigen::MatrixXd H_kept;
  Eigen::VectorXd g_kept;
  MarginalizeLeading(kPoseTangent, sys.H, sys.g, &H_kept, &g_kept);
  const std::array<Pose, 2> first = {w.poses[1], w.poses[2]};
  MarginalizationPrior prior({all[1], all[2]}, H_kept, g_kept);
  // Later optimisation moves poses 1 and 2 (2 cm, ~0.6°); landmarks B are observed from them.
  for (int k = 1; k < 3; ++k) {
    const Vector6d step = (Vector6d() << 0.004, -0.008, 0.01 * k, 0.02, -0.01 * k, 0.015).finished();
    w.poses[k] = ToPose(GetPose(w.poses[k].data()) * ExpSE3(step));
  }
  std::vector<FactorRef> window = {{&prior, nullptr, prior.BlockPointers()}};
  w.Observe(1, w.B, &window);
  w.Observe(2, w.B, &window);
  std::vector<double*> lm_B;
  for (auto& P : w.B) lm_B.push_back(P.data());

  const std::vector<StateBlock> with_first = {{w.poses[1].data(), kPoseSize, &manifold, first[0].data()},
                                              {w.poses[2].data(), kPoseSize, &manifold, first[1].data()}};
  const ReducedSystem fej = LinearizeAndEliminate(window, with_first, lm_B);
  const ReducedSystem current = LinearizeAndEliminate(window, {all[1], all[2]}, lm_B);
  ASSERT_EQ(prior.rank(), 6) << "two poses' 12 dimensions less the 6-dof gauge of vision alone";
  for (const bool rotation : {false, true}) {
    const Eigen::VectorXd n_first = GaugeDirection({first[0].data(), first[1].data()}, rotation);
    // Information along the gauge direction, against ‖H‖ (that along a generic direction).
    const double scale = fej.H.norm() * n_first.squaredNorm();
    EXPECT_LT(std::abs(n_first.dot(fej.H * n_first)), 1e-9 * scale) << (rotation ? "yaw" : "translation");
  }
  // Linearised at the current values, the prior (at the first estimates) and the factors of B
  // (at the current values) see different yaw directions, so the window gains yaw information
  // along both. (A global translation stays unobservable either way: its tangent direction
  // does not depend on the positions.)
  const Eigen::VectorXd yaw_first = GaugeDirection({first[0].data(), first[1].data()}, true);
  const Eigen::VectorXd yaw_current = GaugeDirection({w.poses[1].data(), w.poses[2].data()}, true);
  // nᵀHn is the information on a common yaw of both poses [rad⁻²]: > 1 is a 1σ below 1 rad that
  // no measurement gave (with first estimates it is < 1e-9·‖H‖·‖n‖², ~1e-5, above).
  EXPECT_GT(yaw_first.dot(current.H * yaw_first), 1.0);
  EXPECT_GT(yaw_current.dot(current.H * yaw_current), 1.0);
}

TEST(VioLinearization, ALandmarkThatCannotBeEliminatedAddsNoInformation) {
  // Poses 1 and 2 with landmarks B; one more point seen once, by the left camera only: its
  // depth is unobserved (H_ll singular), so it must leave H and g as they are without it. Kept
  // with its pose terms, it would be a known point in the odometry frame, a compass for yaw.
  StereoWindow w;
  const PoseManifold manifold;
  std::vector<FactorRef> factors;
  w.Observe(1, w.B, &factors);
  w.Observe(2, w.B, &factors);
  std::vector<double*> landmarks;
  for (auto& P : w.B) landmarks.push_back(P.data());
  const std::vector<StateBlock> states = {{w.poses[1].data(), kPoseSize, &manifold}, {w.poses[2].data(), kPoseSize, &manifold}};
  const ReducedSystem without = LinearizeAndEliminate(factors, states, landmarks);

  Eigen::Vector3d far = GetPose(w.poses[1].data()) * w.cam.T_body_cam * Eigen::Vector3d(0.3, -0.2, 4.0);
  const Eigen::Vector3d P = (GetPose(w.poses[1].data()) * w.cam.T_body_cam).inverse() * far;
  StereoObservation mono{w.cam.fx * P.x() / P.z() + w.cam.cx + 0.7, w.cam.fy * P.y() / P.z() + w.cam.cy - 0.4, 0.0, false};
  std::unique_ptr<ceres::CostFunction> cost(StereoReprojectionResidual::Create(w.cam, mono, 0.5));
  factors.push_back({cost.get(), &w.huber, {w.poses[1].data(), far.data()}});
  landmarks.push_back(far.data());
  const ReducedSystem with = LinearizeAndEliminate(factors, states, landmarks);
  EXPECT_LT((with.H - without.H).norm(), 1e-12 * without.H.norm()) << (with.H - without.H).norm();
  EXPECT_LT((with.g - without.g).norm(), 1e-12 * without.g.norm());
}

TEST(VioLinearization, LandmarksAreEliminatedInTheGivenOrderNotInAddressOrder) {
  // The same window twice: once with the landmarks stored in their order, once stored back to
  // front. Given in the same order, they must give H and g bit for bit: the sums of the Schur
  // complements may not follow the heap (addresses differ from run to run when other threads
  // allocate, and in address order the VIO's results did too).
  StereoWindow w;
  const PoseManifold manifold;
  std::vector<Eigen::Vector3d> points = w.A;
  points.insert(points.end(), w.B.begin(), w.B.end());
  std::vector<FactorRef> forward;
  for (int k = 0; k < 3; ++k) w.Observe(k, points, &forward);
  std::vector<Eigen::Vector3d> stored_backwards(points.rbegin(), points.rend());
  const size_t n = points.size();
  std::vector<double*> in_order, in_order_backwards;
  for (size_t i = 0; i < n; ++i) {
    in_order.push_back(points[i].data());
    in_order_backwards.push_back(stored_backwards[n - 1 - i].data());
  }
  std::vector<FactorRef> backwards = forward;
  for (FactorRef& f : backwards) {
    const size_t i = static_cast<size_t>(std::find(in_order.begin(), in_order.end(), f.blocks[1]) - in_order.begin());
    ASSERT_LT(i, n);
    f.blocks[1] = in_order_backwards[i];
  }
  std::vector<StateBlock> states;
  for (auto& pose : w.poses) states.push_back({pose.data(), kPoseSize, &manifold});
  const ReducedSystem a = LinearizeAndEliminate(forward, states, in_order);
  const ReducedSystem b = LinearizeAndEliminate(backwards, states, in_order_backwards);
  EXPECT_TRUE(a.H == b.H) << "largest difference " << (a.H - b.H).cwiseAbs().maxCoeff();
  EXPECT_TRUE(a.g == b.g) << "largest difference " << (a.g - b.g).cwiseAbs().maxCoeff();
  // Eliminated back to front instead, the sums differ in their last bits: the check above sees order.
  const std::vector<double*> reversed(in_order.rbegin(), in_order.rend());
  const ReducedSystem c = LinearizeAndEliminate(forward, states, reversed);
  EXPECT_FALSE(a.H == c.H);
  EXPECT_LT((a.H - c.H).norm(), 1e-12 * a.H.norm());
}

}  // namespace
}  // namespace regolith::slam::vio
