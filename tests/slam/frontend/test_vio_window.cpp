// The VIO window's result may not depend on where the heap put its blocks. In `regolith run`
// rendering and SGM threads allocate between frames, so the window's landmarks and states land
// at addresses that differ from run to run; Ceres orders the blocks of an elimination group by
// address, and the order of the sums in its Schur complement with them. The window therefore
// solves on a copy in window order (vio_window.cpp), and this test runs the same window twice,
// the second time with the heap shuffled before every allocation-heavy step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "slam/frontend/vio/imu_preintegration.h"
#include "slam/frontend/vio/vio_window.h"

namespace regolith::slam::vio {
namespace {

constexpr int kFrames = 14;
constexpr double kFrameDt = 0.2;      // [s]
constexpr int kImuPerFrame = 10;
constexpr double kSpeedMps = 0.3;     // along body x, which is world x
constexpr int kPoints = 400;

StereoCamera Camera() {
  StereoCamera cam;
  cam.fx = cam.fy = 290;
  cam.cx = 171.5;
  cam.cy = 127.5;
  cam.baseline_m = 0.09;
  Eigen::Matrix3d R_body_cam;  // camera z along body x, camera x along −body y, camera y along −body z
  R_body_cam.col(0) = -Eigen::Vector3d::UnitY();
  R_body_cam.col(1) = -Eigen::Vector3d::UnitZ();
  R_body_cam.col(2) = Eigen::Vector3d::UnitX();
  cam.T_body_cam.linear() = R_body_cam;
  return cam;
}

// Points on a rough wall 6–10 m ahead.
std::vector<Eigen::Vector3d> Wall() {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < kPoints; ++i) {
    const double y = -4.0 + 8.0 * ((i * 37) % kPoints) / kPoints, z = -2.0 + 4.0 * ((i * 91) % kPoints) / kPoints;
    points.emplace_back(6.0 + 4.0 * ((i * 53) % kPoints) / kPoints, y, z);
  }
  return points;
}

// Frame k's stereo tracks of the points in view, with a repeatable sub-pixel error.
// fixed_age >= 0: every track reports that age instead of k.
std::vector<Track> TracksAt(int k, const StereoCamera& cam, const std::vector<Eigen::Vector3d>& points, int fixed_age = -1) {
  Eigen::Isometry3d T_odom_body = Eigen::Isometry3d::Identity();
  T_odom_body.translation() = Eigen::Vector3d(kSpeedMps * kFrameDt * k, 0, 0);
  const Eigen::Isometry3d T_cam_odom = (T_odom_body * cam.T_body_cam).inverse();
  std::vector<Track> tracks;
  for (int i = 0; i < kPoints; ++i) {
    const Eigen::Vector3d P = T_cam_odom * points[i];
    Track t;
    t.id = i;
    t.left = cv::Point2f(static_cast<float>(cam.fx * P.x() / P.z() + cam.cx + 0.3 * std::sin(1.7 * i + 0.9 * k)),
                         static_cast<float>(cam.fy * P.y() / P.z() + cam.cy + 0.3 * std::cos(2.3 * i + 1.1 * k)));
    t.right = t.left - cv::Point2f(static_cast<float>(cam.fx * cam.baseline_m / P.z() + 0.2 * std::sin(0.7 * i + k)), 0.0f);
    t.has_right = true;
    t.age = fixed_age >= 0 ? fixed_age : k;
    if (t.left.x < 0 || t.left.x > 343 || t.left.y < 0 || t.left.y > 255 || t.right.x < 0) continue;
    tracks.push_back(t);
  }
  return tracks;
}

// Allocates and frees blocks of the sizes the window allocates, in a shuffled order, keeping
// every other one: later allocations come back in an order unrelated to their time.
class HeapShuffler {
 public:
  void Shuffle() {
    std::vector<std::unique_ptr<char[]>> blocks;
    const size_t sizes[] = {48, 96, 112, 128, 160, 224, 256};
    for (int i = 0; i < 700; ++i) blocks.emplace_back(new char[sizes[i % 7]]);
    std::vector<size_t> order(blocks.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng_);
    for (size_t i : order) {
      if (i % 2) blocks[i].reset();
      else kept_.push_back(std::move(blocks[i]));
    }
  }

 private:
  std::mt19937 rng_{7};
  std::vector<std::unique_ptr<char[]>> kept_;
};

struct Result {
  std::vector<double> pose, speed_bias;
  Matrix6d cov;  ///< of the newest pose
};

Result RunWindow(HeapShuffler* shuffler, const VioConfig& config = VioConfig{}, int fixed_age = -1) {
  const StereoCamera cam = Camera();
  const std::vector<Eigen::Vector3d> points = Wall();
  VioWindow window(config, cam);
  Vector15d sigma;
  sigma << Eigen::Vector3d::Constant(1e-3), Eigen::Vector3d::Constant(1e-3), Eigen::Vector3d::Constant(0.01),
      Eigen::Vector3d::Constant(1e-3), Eigen::Vector3d::Constant(0.01);
  window.Start(0, Eigen::Isometry3d::Identity(), Eigen::Vector3d(kSpeedMps, 0, 0), Eigen::Vector3d::Zero(),
               Eigen::Vector3d::Zero(), sigma);
  window.AddObservations(TracksAt(0, cam, points, fixed_age));
  const Eigen::Vector3d gyro = Eigen::Vector3d::Zero(), accel(0, 0, config.imu.gravity_mps2);
  for (int k = 1; k < kFrames; ++k) {
    auto pre = std::make_shared<ImuPreintegration>(window.newest().gyro_bias(), window.newest().accel_bias(), config.imu);
    for (int j = 0; j < kImuPerFrame; ++j) pre->Integrate(kFrameDt / kImuPerFrame, gyro, accel, gyro, accel);
    if (shuffler) shuffler->Shuffle();
    window.AddState(static_cast<int64_t>(std::llround(k * kFrameDt * 1e9)), pre);
    if (shuffler) shuffler->Shuffle();
    window.AddObservations(TracksAt(k, cam, points, fixed_age));
    if (shuffler) shuffler->Shuffle();
    window.Optimize();
    window.MarginalizeIfFull();
  }
  const WindowState& s = window.newest();
  const WindowCovariance wc = window.Covariance();
  EXPECT_TRUE(wc.valid);
  return {{s.pose, s.pose + kPoseSize}, {s.speed_bias, s.speed_bias + kSpeedBiasSize}, wc.newest};
}

double LargestDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

TEST(VioWindow, TheResultDoesNotDependOnWhereTheHeapPutItsBlocks) {
  const Result plain = RunWindow(nullptr);
  HeapShuffler shuffler;
  const Result shuffled = RunWindow(&shuffler);
  // The window followed the motion (so the comparison is of a working estimator).
  EXPECT_NEAR(plain.pose[0], kSpeedMps * kFrameDt * (kFrames - 1), 0.02);
  EXPECT_EQ(plain.pose, shuffled.pose) << "largest difference " << LargestDifference(plain.pose, shuffled.pose);
  EXPECT_EQ(plain.speed_bias, shuffled.speed_bias)
      << "largest difference " << LargestDifference(plain.speed_bias, shuffled.speed_bias);
}


// KLT chained frame to frame drifts as a random walk (0.3 px per √frame measured on quick lab
// against the exact projections): an observation after `age` frames has
// σ² = pixel_sigma_px² + age·pixel_sigma_growth_px². Tracks that all report age 9 under the
// growing model must give exactly the window of a flat σ = √(0.5² + 9·0.3²) ≈ 1.03 px, and at
// age 0 exactly that of σ = pixel_sigma_px.
TEST(VioWindow, ATracksPixelSigmaGrowsWithItsAgeAsARandomWalk) {
  VioConfig growing;
  growing.pixel_sigma_px = 0.5;
  growing.pixel_sigma_growth_px = 0.3;
  VioConfig flat_old = growing, flat_new = growing;
  flat_old.pixel_sigma_growth_px = flat_new.pixel_sigma_growth_px = 0.0;
  flat_old.pixel_sigma_px = std::sqrt(0.5 * 0.5 + 9 * 0.3 * 0.3);
  const Result old_growing = RunWindow(nullptr, growing, 9), old_flat = RunWindow(nullptr, flat_old, 9);
  const Result new_growing = RunWindow(nullptr, growing, 0), new_flat = RunWindow(nullptr, flat_new, 0);
  EXPECT_LT(LargestDifference(old_growing.pose, old_flat.pose), 1e-9);
  EXPECT_LT((old_growing.cov - old_flat.cov).norm(), 1e-9 * old_flat.cov.norm());
  EXPECT_LT(LargestDifference(new_growing.pose, new_flat.pose), 1e-9);
  EXPECT_LT((new_growing.cov - new_flat.cov).norm(), 1e-9 * new_flat.cov.norm());
  // Old tracks are worth less: the newest pose is less certain.
  EXPECT_GT(old_growing.cov.trace(), 1.5 * new_growing.cov.trace());
}

}  // namespace
}  // namespace regolith::slam::vio
