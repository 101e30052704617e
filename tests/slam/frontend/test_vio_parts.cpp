// The parts of the stereo VIO that do not need the simulator: the pose manifold, the stereo
// reprojection residual, the Schur-complement marginalisation against the exact marginal of a
// linear-Gaussian problem, and the feature tracker on exact stereo views of a textured plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <set>
#include <ceres/autodiff_cost_function.h>

#include "slam/common/se3.h"
#include "slam/frontend/vio/feature_tracker.h"
#include "slam/frontend/vio/imu_preintegration.h"
#include "slam/frontend/vio/linear_system.h"
#include "slam/frontend/vio/marginalization_prior.h"
#include "slam/frontend/vio/pose_manifold.h"
#include "slam/frontend/vio/reprojection_residual.h"
#include "tests/slam/frontend/synthetic_stereo.h"

namespace regolith::slam::vio {
namespace {

Eigen::Isometry3d SomePose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = ExpSO3(Eigen::Vector3d(0.3, -0.2, 1.1));
  T.translation() = Eigen::Vector3d(1.0, -2.0, 0.5);
  return T;
}

TEST(VioPoseManifold, PlusIsTheRightPerturbationOfSe3AndMinusInvertsIt) {
  const PoseManifold manifold;
  double x[kPoseSize], y[kPoseSize], back[kPoseTangent];
  SetPose(SomePose(), x);
  Vector6d delta;
  delta << 2e-4, -1e-4, 3e-4, 1e-4, 2e-4, -3e-4;
  ASSERT_TRUE(manifold.Plus(x, delta.data(), y));
  // First order: T·Exp(ξ) of se3.h (rotation first, body frame).
  const Eigen::Isometry3d expected = Oplus(SomePose(), delta);
  EXPECT_LT((GetPose(y).matrix() - expected.matrix()).norm(), 1e-7);
  ASSERT_TRUE(manifold.Minus(y, x, back));
  EXPECT_LT((Eigen::Map<Vector6d>(back) - delta).norm(), 1e-12);
  // A large step, too: ⊟ undoes ⊞ exactly.
  delta << 0.5, -0.4, 0.3, 1.0, -2.0, 0.7;
  ASSERT_TRUE(manifold.Plus(x, delta.data(), y));
  ASSERT_TRUE(manifold.Minus(y, x, back));
  EXPECT_LT((Eigen::Map<Vector6d>(back) - delta).norm(), 1e-9);
}

TEST(VioReprojection, ResidualVanishesAtTheExactProjectionAndMeasuresPixels) {
  StereoCamera cam;
  cam.fx = 580;
  cam.fy = 575;
  cam.cx = 343.5;
  cam.cy = 255.5;
  cam.baseline_m = 0.09;
  cam.T_body_cam.linear() = ExpSO3(Eigen::Vector3d(-1.2, 0.1, -1.5));
  cam.T_body_cam.translation() = Eigen::Vector3d(0.2, 0.0, 0.9);
  const Eigen::Isometry3d T_odom_body = SomePose();
  const Eigen::Vector3d P_cam(0.4, -0.3, 2.5);
  const Eigen::Vector3d P_odom = T_odom_body * cam.T_body_cam * P_cam;
  StereoObservation obs;
  obs.u_left = cam.fx * P_cam.x() / P_cam.z() + cam.cx;
  obs.v_left = cam.fy * P_cam.y() / P_cam.z() + cam.cy;
  obs.u_right = obs.u_left - cam.fx * cam.baseline_m / P_cam.z();  // disparity f·B/Z
  obs.has_right = true;
  double pose[kPoseSize];
  SetPose(T_odom_body, pose);
  const std::unique_ptr<ceres::CostFunction> cost(StereoReprojectionResidual::Create(cam, obs, 0.5));
  const double* blocks[2] = {pose, P_odom.data()};
  double r[3];
  ASSERT_TRUE(cost->Evaluate(blocks, r, nullptr));
  EXPECT_LT(Eigen::Map<Eigen::Vector3d>(r).norm(), 1e-9);
  // One pixel off on the right image is 1/σ = 2 on the third residual only.
  obs.u_right += 1.0;
  const std::unique_ptr<ceres::CostFunction> shifted(StereoReprojectionResidual::Create(cam, obs, 0.5));
  ASSERT_TRUE(shifted->Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(r[0], 0.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  EXPECT_NEAR(r[2], -2.0, 1e-9);
  // Behind the camera: the evaluation fails, so Ceres rejects the step.
  const Eigen::Vector3d behind = T_odom_body * cam.T_body_cam * Eigen::Vector3d(0.0, 0.0, -1.0);
  const double* behind_blocks[2] = {pose, behind.data()};
  EXPECT_FALSE(cost->Evaluate(behind_blocks, r, nullptr));
}

// r = W·(A·x_a + B·x_b − c), a linear factor on two 3-vectors.
struct LinearPair {
  Eigen::Matrix3d A, B, W;
  Eigen::Vector3d c;
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    const Eigen::Matrix<T, 3, 1> e = A.cast<T>() * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(a) +
                                     B.cast<T>() * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(b) - c.cast<T>();
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(r);
    out = W.cast<T>() * e;
    return true;
  }
};

ceres::CostFunction* Pair(uint64_t seed) {
  srand(static_cast<unsigned>(seed));
  auto* f = new LinearPair{Eigen::Matrix3d::Identity() + 0.3 * Eigen::Matrix3d::Random(),
                           -Eigen::Matrix3d::Identity() + 0.3 * Eigen::Matrix3d::Random(),
                           Eigen::Matrix3d::Identity() * (1.0 + 0.1 * static_cast<double>(seed % 5)) + 0.1 * Eigen::Matrix3d::Random(),
                           Eigen::Vector3d::Random()};
  return new ceres::AutoDiffCostFunction<LinearPair, 3, 3, 3>(f);
}

// r = W·(x − c), a prior on one 3-vector.
struct LinearUnary {
  Eigen::Matrix3d W;
  Eigen::Vector3d c;
  template <class T>
  bool operator()(const T* x, T* r) const {
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(r);
    out = W.cast<T>() * (Eigen::Map<const Eigen::Matrix<T, 3, 1>>(x) - c.cast<T>());
    return true;
  }
};

TEST(VioMarginalization, SchurPriorGivesTheExactMarginalOfALinearGaussianProblem) {
  // States x0, x1, x2 and a landmark l (3-vectors), a prior on x0, chain factors and l seen
  // from all three. Marginalising x0 with l must leave exactly the information the full
  // problem has on (x1, x2).
  Eigen::Vector3d x0(0.1, 0.2, 0.3), x1(1.0, 0.1, -0.2), x2(2.0, -0.3, 0.1), l(1.5, 2.0, 0.5);
  std::vector<std::unique_ptr<ceres::CostFunction>> owned;
  owned.emplace_back(new ceres::AutoDiffCostFunction<LinearUnary, 3, 3>(
      new LinearUnary{2.0 * Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.1, 0.2)}));
  for (uint64_t k = 2; k <= 6; ++k) owned.emplace_back(Pair(k));
  const std::vector<FactorRef> all = {
      {owned[0].get(), nullptr, {x0.data()}},            {owned[1].get(), nullptr, {x0.data(), x1.data()}},
      {owned[2].get(), nullptr, {x1.data(), x2.data()}}, {owned[3].get(), nullptr, {l.data(), x0.data()}},
      {owned[4].get(), nullptr, {l.data(), x1.data()}},  {owned[5].get(), nullptr, {l.data(), x2.data()}}};
  const std::vector<StateBlock> states = {{x0.data(), 3, nullptr}, {x1.data(), 3, nullptr}, {x2.data(), 3, nullptr}};
  // The reference keeps l as a state: the plain joint information, inverted, no Schur code.
  std::vector<StateBlock> joint = states;
  joint.push_back({l.data(), 3, nullptr});
  const ReducedSystem full = LinearizeAndEliminate(all, joint, {});
  const Eigen::MatrixXd cov_x12 = full.H.inverse().block(3, 3, 6, 6);

  // Marginalise x0 with its factors and the landmark (all observations of l).
  const std::vector<FactorRef> touching = {all[0], all[1], all[3], all[4], all[5]};
  const ReducedSystem sys = LinearizeAndEliminate(touching, states, {l.data()});
  Eigen::MatrixXd H_kept;
  Eigen::VectorXd g_kept;
  MarginalizeLeading(3, sys.H, sys.g, &H_kept, &g_kept);
  const std::vector<StateBlock> kept = {states[1], states[2]};
  MarginalizationPrior prior(kept, H_kept, g_kept);
  // The prior as a factor, with the remaining x1–x2 factor: the information on (x1, x2).
  const std::vector<FactorRef> after = {{&prior, nullptr, prior.BlockPointers()}, all[2]};
  const ReducedSystem remaining = LinearizeAndEliminate(after, kept, {});
  const Eigen::MatrixXd cov_after = remaining.H.inverse();
  EXPECT_LT((cov_after - cov_x12).norm(), 1e-8 * cov_x12.norm()) << cov_after << "\nvs\n" << cov_x12;
  // The prior's residual reproduces H* and g* at the linearisation point.
  const ReducedSystem prior_only = LinearizeAndEliminate({{&prior, nullptr, prior.BlockPointers()}}, kept, {});
  EXPECT_LT((prior_only.H - H_kept).norm(), 1e-8 * H_kept.norm());
  EXPECT_LT((prior_only.g - g_kept).norm(), 1e-8 * std::max(1.0, g_kept.norm()));
  // The Gauss–Newton step of the reduced problem equals that of the full one on (x1, x2).
  const Eigen::VectorXd step_full = -full.H.ldlt().solve(full.g);
  const Eigen::VectorXd step_after = -remaining.H.ldlt().solve(remaining.g);
  EXPECT_LT((step_after - step_full.segment(3, 6)).norm(), 1e-8 * std::max(1.0, step_full.norm()));
  // Eliminating l by the Schur complement gives the same (x0, x1, x2) information as the joint.
  const ReducedSystem eliminated = LinearizeAndEliminate(all, states, {l.data()});
  const Eigen::MatrixXd cov_joint = full.H.inverse().topLeftCorner(9, 9);
  EXPECT_LT((eliminated.H.inverse() - cov_joint).norm(), 1e-8 * cov_joint.norm());
}

// r = 10·(x − x0) over a pose block's 7 doubles: an anchor that makes H invertible.
struct PoseAnchor {
  std::array<double, kPoseSize> x0;
  template <class T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < kPoseSize; ++i) r[i] = T(10.0) * (x[i] - T(x0[i]));
    return true;
  }
};

// The stereo reprojection factors take a fixed-size path in LinearizeAndEliminate. Against the
// general path (the same factors with the landmarks kept as Euclidean states, then eliminated
// by hand from the joint H and g) it must give the same reduced system, with the Huber loss
// active on one observation 10σ off.
TEST(VioMarginalization, StereoFactorPathEqualsTheGeneralPathWithTheLossApplied) {
  StereoCamera cam;
  cam.fx = cam.fy = 290;
  cam.cx = 171.5;
  cam.cy = 127.5;
  cam.baseline_m = 0.09;
  cam.T_body_cam.linear() = ExpSO3(Eigen::Vector3d(-1.2, 0.0, -1.57));
  std::vector<Eigen::Isometry3d> T_odom_body = {SomePose(), SomePose()};
  T_odom_body[1].translation() += T_odom_body[1].linear() * Eigen::Vector3d(0.3, 0.05, 0.0);
  std::array<std::array<double, kPoseSize>, 2> poses;
  for (int k = 0; k < 2; ++k) SetPose(T_odom_body[k], poses[k].data());
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 4; ++i)
    points.push_back(T_odom_body[0] * cam.T_body_cam * Eigen::Vector3d(-0.6 + 0.4 * i, 0.2 * (i % 2), 2.0 + 0.5 * i));
  const PoseManifold manifold;
  const ceres::HuberLoss huber(3.0);
  std::vector<std::unique_ptr<ceres::CostFunction>> owned;
  std::vector<FactorRef> factors;
  for (int k = 0; k < 2; ++k) {
    owned.emplace_back(new ceres::AutoDiffCostFunction<PoseAnchor, kPoseSize, kPoseSize>(new PoseAnchor{poses[k]}));
    factors.push_back({owned.back().get(), nullptr, {poses[k].data()}});
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d P = (T_odom_body[k] * cam.T_body_cam).inverse() * points[i];
      StereoObservation o{cam.fx * P.x() / P.z() + cam.cx, cam.fy * P.y() / P.z() + cam.cy,
                          cam.fx * (P.x() - cam.baseline_m) / P.z() + cam.cx, true};
      o.u_left += 0.3 * static_cast<double>(i) - 0.2 * k;  // small pixel errors, so that g ≠ 0
      if (k == 1 && i == 2) o.v_left += 5.0;                // 10σ: the Huber loss is active
      owned.emplace_back(StereoReprojectionResidual::Create(cam, o, 0.5));
      factors.push_back({owned.back().get(), &huber, {poses[k].data(), points[i].data()}});
    }
  }
  const std::vector<StateBlock> states = {{poses[0].data(), kPoseSize, &manifold}, {poses[1].data(), kPoseSize, &manifold}};
  std::vector<double*> landmarks;
  std::vector<StateBlock> joint = states;
  for (auto& P : points) {
    landmarks.push_back(P.data());
    joint.push_back({P.data(), 3, nullptr});
  }
  const ReducedSystem fast = LinearizeAndEliminate(factors, states, landmarks);
  const ReducedSystem full = LinearizeAndEliminate(factors, joint, {});  // every factor on the general path
  const Eigen::MatrixXd Hxx = full.H.topLeftCorner(12, 12), Hxl = full.H.topRightCorner(12, 12),
                        Hll = full.H.bottomRightCorner(12, 12);
  const Eigen::MatrixXd H_ref = Hxx - Hxl * Hll.ldlt().solve(Hxl.transpose());
  const Eigen::VectorXd g_ref = full.g.head(12) - Hxl * Hll.ldlt().solve(full.g.tail(12));
  ASSERT_GT(g_ref.norm(), 1.0) << "the test needs residuals";
  EXPECT_LT((fast.H - H_ref).norm(), 1e-9 * H_ref.norm()) << fast.H << "\nvs\n" << H_ref;
  EXPECT_LT((fast.g - g_ref).norm(), 1e-9 * g_ref.norm()) << fast.g.transpose() << "\nvs\n" << g_ref.transpose();
}

struct TrackerCase {
  testing::TexturedPlane plane{Eigen::Vector3d(0, 0, 1), 2.0, 0.006, testing::MakeTexture(1024, 5)};
  StereoCalibration calib = testing::MakeCalibration(0.5);
};

cv::Point2f Project(const StereoCalibration& c, const Eigen::Vector3d& P) {
  return {static_cast<float>(c.fx() * P.x() / P.z() + c.cx()), static_cast<float>(c.fy() * P.y() / P.z() + c.cy())};
}

TEST(VioFeatureTracker, TracksFollowTheExactImageMotionAndStereoGivesTheExactDisparity) {
  const TrackerCase tc;
  Eigen::Isometry3d T1 = Eigen::Isometry3d::Identity();
  T1.linear() = ExpSO3(Eigen::Vector3d(0.0, 2.0 * M_PI / 180.0, 0.0));
  T1.translation() = Eigen::Vector3d(0.03, 0.01, 0.05);
  cv::Mat depth0;
  const StereoFrame f0 = testing::RenderStereo(tc.plane, Eigen::Isometry3d::Identity(), tc.calib, 1.0, 3, &depth0);
  const StereoFrame f1 = testing::RenderStereo(tc.plane, T1, tc.calib, 1.0, 4);
  FeatureTracker tracker(FeatureTrackerConfig{});
  const std::vector<Track> first = tracker.Process(f0.left, f0.right);
  ASSERT_GT(first.size(), 100u);
  std::vector<double> disparity_err;
  for (const Track& t : first) {
    if (!t.has_right) continue;
    const double z = depth0.at<float>(cvRound(t.left.y), cvRound(t.left.x));
    disparity_err.push_back(std::abs((t.left.x - t.right.x) - tc.calib.fx() * tc.calib.baseline_m / z));
  }
  ASSERT_GT(disparity_err.size(), 0.8 * first.size());
  std::sort(disparity_err.begin(), disparity_err.end());
  EXPECT_LT(disparity_err[disparity_err.size() / 2], 0.2);
  EXPECT_LT(disparity_err[disparity_err.size() * 9 / 10], 0.5);

  std::map<int64_t, cv::Point2f> before;
  for (const Track& t : first) before[t.id] = t.left;
  const std::vector<Track> second = tracker.Process(f1.left, f1.right);
  std::vector<double> err;
  for (const Track& t : second) {
    if (t.age == 0) continue;
    ASSERT_TRUE(before.count(t.id)) << "a tracked feature changed its id";
    const cv::Point2f p0 = before[t.id];
    const double z = depth0.at<float>(cvRound(p0.y), cvRound(p0.x));
    const Eigen::Vector3d P0((p0.x - tc.calib.cx()) * z / tc.calib.fx(), (p0.y - tc.calib.cy()) * z / tc.calib.fy(), z);
    const cv::Point2f expected = Project(tc.calib, T1.inverse() * P0);
    err.push_back(cv::norm(t.left - expected));
  }
  ASSERT_GT(err.size(), 0.8 * first.size()) << "too few tracks survived a small motion";
  std::sort(err.begin(), err.end());
  EXPECT_LT(err[err.size() / 2], 0.3);
  EXPECT_LT(err[err.size() * 9 / 10], 1.0);
  EXPECT_EQ(tracker.tracked_from_previous(), static_cast<int>(err.size()));
}

// The top half of the image is blank wall: flat grey plus sensor noise (σ = 1.5 grey levels),
// as in the lab scenes. Its noise corners are weak against the textured floor's, and must not
// be tracked: KLT on noise follows its start guess, which biased the lab's yaw (the wall
// corners had passed a quality threshold relative to each grid cell's best corner).
TEST(VioFeatureTracker, BlankNoisyRegionsGetNoCorners) {
  const TrackerCase tc;
  const StereoFrame f = testing::RenderStereo(tc.plane, Eigen::Isometry3d::Identity(), tc.calib, 1.0, 3);
  cv::Mat left = f.left.clone(), right = f.right.clone();
  const int blank_rows = left.rows / 2;
  cv::Mat noise(blank_rows, left.cols, CV_32F);
  for (cv::Mat* image : {&left, &right}) {
    cv::randn(noise, 128.0, 1.5);
    noise.convertTo((*image)(cv::Rect(0, 0, left.cols, blank_rows)), CV_8U);
  }
  FeatureTracker tracker(FeatureTrackerConfig{});
  const std::vector<Track>& tracks = tracker.Process(left, right);
  ASSERT_GT(tracks.size(), 50u) << "the textured half must give corners";
  int on_blank = 0;
  for (const Track& t : tracks) on_blank += t.left.y < blank_rows - 3 ? 1 : 0;
  EXPECT_EQ(on_blank, 0) << "corners on the blank half, of " << tracks.size();
}

// A KLT window that reaches past the image edge samples OpenCV's reflected border, which does
// not move with the scene: no track may sit closer to the edge than half a window.
TEST(VioFeatureTracker, TracksKeepTheirKltWindowInsideTheImage) {
  const TrackerCase tc;
  Eigen::Isometry3d T1 = Eigen::Isometry3d::Identity();
  T1.linear() = ExpSO3(Eigen::Vector3d(0.0, 3.0 * M_PI / 180.0, 0.0));  // ~15 px: tracks move to the edge
  const StereoFrame f0 = testing::RenderStereo(tc.plane, Eigen::Isometry3d::Identity(), tc.calib, 1.0, 3);
  const StereoFrame f1 = testing::RenderStereo(tc.plane, T1, tc.calib, 1.0, 4);
  const FeatureTrackerConfig config;
  FeatureTracker tracker(config);
  const float margin = static_cast<float>(config.klt_window_px / 2 + 1);
  for (const StereoFrame* f : {&f0, &f1}) {
    const std::vector<Track>& tracks = tracker.Process(f->left, f->right);
    ASSERT_GT(tracks.size(), 100u);
    for (const Track& t : tracks) {
      EXPECT_GE(std::min(t.left.x, t.left.y), margin) << "track " << t.id;
      EXPECT_LE(t.left.x, f->left.cols - 1 - margin) << "track " << t.id;
      EXPECT_LE(t.left.y, f->left.rows - 1 - margin) << "track " << t.id;
    }
  }
}

TEST(VioFeatureTracker, GyroPredictedStartKeepsTracksThroughAFastTurn) {
  const TrackerCase tc;
  const double angle = 14.0 * M_PI / 180.0;  // one 5 Hz frame at 70°/s: ~70 px at f = 290 px
  Eigen::Isometry3d T1 = Eigen::Isometry3d::Identity();
  T1.linear() = ExpSO3(Eigen::Vector3d(0.0, angle, 0.0));
  const StereoFrame f0 = testing::RenderStereo(tc.plane, Eigen::Isometry3d::Identity(), tc.calib, 1.0, 3);
  const StereoFrame f1 = testing::RenderStereo(tc.plane, T1, tc.calib, 1.0, 4);
  FeatureTrackerConfig config;
  config.klt_levels = 1;  // a shallow pyramid cannot bridge the turn without the prediction
  const auto survived = [&](const cv::Matx33d* H) {
    FeatureTracker tracker(config);
    tracker.Process(f0.left, f0.right);
    const int before = static_cast<int>(tracker.tracks().size());
    tracker.Process(f1.left, f1.right, H);
    return static_cast<double>(tracker.tracked_from_previous()) / before;
  };
  const Eigen::Matrix3d H = tc.calib.K * T1.linear().transpose() * tc.calib.K.inverse();
  cv::Matx33d Hcv;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Hcv(r, c) = H(r, c);
  const double with = survived(&Hcv), without = survived(nullptr);
  EXPECT_GT(with, 0.5) << "with the gyro prediction";
  EXPECT_LT(without, 0.5 * with) << "the test turn is too easy: KLT alone follows it";
}

}  // namespace
}  // namespace regolith::slam::vio

namespace regolith::slam::vio {
namespace {

// A roll at 0.8 rad/s at rest turns gravity in the body frame: the case where the specific
// force must be rotated by the mid-interval attitude (the simulator's rover paths turn mostly
// about gravity, which leaves it unchanged). With ΔR_k instead of ΔR_m, Δv is off by ~1 cm/s.
TEST(VioPreintegration, RollAtRestMatchesTheAnalyticDeltas) {
  const double w = 0.8, g = 9.81, rate = 200.0, span = 0.5;
  std::vector<ImuSample> samples;
  for (int k = 0; k <= static_cast<int>(span * rate) + 1; ++k) {
    const double t = k / rate;
    const Eigen::Matrix3d R_wb = ExpSO3(Eigen::Vector3d(w * t, 0, 0));
    samples.push_back({static_cast<int64_t>(std::llround(t * 1e9)), Eigen::Vector3d(w, 0, 0),
                       R_wb.transpose() * Eigen::Vector3d(0, 0, g)});  // specific force at rest
  }
  ImuPreintegration pre(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ImuNoiseConfig{});
  ASSERT_TRUE(pre.IntegrateSpan(samples, 0, static_cast<int64_t>(span * 1e9)));
  // At rest from R_0 = I: v_j = v_i = 0, p_j = p_i, so Δv = −g_w·Δt and Δp = −½g_w·Δt², g_w = (0, 0, −g).
  const Eigen::Vector3d dv_true(0, 0, g * span), dp_true(0, 0, 0.5 * g * span * span);
  EXPECT_LT((pre.dv() - dv_true).norm(), 1e-3) << pre.dv().transpose();
  EXPECT_LT((pre.dp() - dp_true).norm(), 1e-3) << pre.dp().transpose();
  EXPECT_LT(LogSO3(ExpSO3(Eigen::Vector3d(w * span, 0, 0)).transpose() * pre.dR()).norm(), 1e-9);
  // Re-propagating at new biases equals integrating at them from the start.
  const Eigen::Vector3d bg(0.01, -0.02, 0.005), ba(0.1, 0.05, -0.2);
  ImuPreintegration fresh(bg, ba, ImuNoiseConfig{});
  ASSERT_TRUE(fresh.IntegrateSpan(samples, 0, static_cast<int64_t>(span * 1e9)));
  pre.Repropagate(bg, ba);
  EXPECT_LT((pre.dv() - fresh.dv()).norm(), 1e-12);
  EXPECT_LT((pre.dp() - fresh.dp()).norm(), 1e-12);
  EXPECT_LT((pre.J_p_bg() - fresh.J_p_bg()).norm(), 1e-12);
  EXPECT_LT((pre.covariance() - fresh.covariance()).norm(), 1e-15);
}

}  // namespace
}  // namespace regolith::slam::vio

