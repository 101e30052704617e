#pragma once
// Synthetic pose graphs for the backend tests and benchmark: laps around a square with
// drifting odometry: seeded Gaussian noise per step whose covariance is the one the edges
// report (a consistent odometry, as SimulatedOdometry is), yaw noise dominating.
#include "slam/backend/pose_graph.h"

#include <Eigen/Cholesky>
#include <random>
#include <vector>

namespace regolith::slam::testing {

struct SquareLaps {
  std::vector<Eigen::Isometry3d> T_world_gt;    ///< node i ground truth
  std::vector<Eigen::Isometry3d> T_world_odom;  ///< node i by chaining the odometry
  std::vector<Eigen::Isometry3d> T_i_next;      ///< odometry measurement i → i+1
  Matrix6d odom_cov = Matrix6d::Identity();     ///< covariance given to every odometry edge
  int nodes_per_lap = 0;
};

inline Eigen::Isometry3d SquarePose(int i, int nodes_per_side, double side_m) {
  const int per_lap = 4 * nodes_per_side;
  const int k = i % per_lap, side = k / nodes_per_side, step = k % nodes_per_side;
  const double s = side_m * step / nodes_per_side;
  const Eigen::Vector3d corners[4] = {{0, 0, 0}, {side_m, 0, 0}, {side_m, side_m, 0}, {0, side_m, 0}};
  const Eigen::Vector3d dirs[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = corners[side] + s * dirs[side];
  T.linear() = Eigen::AngleAxisd(side * M_PI / 2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

/// Odometry along ground-truth poses: per step T_i_next = T_true·Exp(ξ), ξ ~ N(0, odom_cov)
/// with roll/pitch 0.003 rad, yaw `yaw_sigma_rad`, translation 0.02 m (1σ per step), seeded.
inline SquareLaps MakeDrive(std::vector<Eigen::Isometry3d> T_world_gt, double yaw_sigma_rad, uint64_t seed) {
  SquareLaps out;
  const double rot_sigma = 0.003, trans_sigma = 0.02;  // roll/pitch [rad], translation [m] per step
  out.odom_cov.diagonal() << rot_sigma * rot_sigma, rot_sigma * rot_sigma, yaw_sigma_rad * yaw_sigma_rad,
      Eigen::Vector3d::Constant(trans_sigma * trans_sigma);
  const Matrix6d L = out.odom_cov.llt().matrixL();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  out.T_world_gt = std::move(T_world_gt);
  out.T_world_odom.push_back(out.T_world_gt[0]);
  for (size_t i = 0; i + 1 < out.T_world_gt.size(); ++i) {
    Vector6d z;
    for (int k = 0; k < 6; ++k) z(k) = n(rng);
    const Vector6d xi = L * z;
    const Eigen::Isometry3d T_true = out.T_world_gt[i].inverse() * out.T_world_gt[i + 1];
    out.T_i_next.push_back(T_true * ExpSE3(xi));
    out.T_world_odom.push_back(out.T_world_odom.back() * out.T_i_next.back());
  }
  return out;
}

/// `num_nodes` nodes, `nodes_per_side` per side of a `side_m` square; node 4·nodes_per_side
/// is back at the start.
inline SquareLaps MakeSquareLaps(int num_nodes, int nodes_per_side, double side_m,
                                 double yaw_sigma_rad, uint64_t seed) {
  std::vector<Eigen::Isometry3d> gt;
  for (int i = 0; i < num_nodes; ++i) gt.push_back(SquarePose(i, nodes_per_side, side_m));
  SquareLaps out = MakeDrive(std::move(gt), yaw_sigma_rad, seed);
  out.nodes_per_lap = 4 * nodes_per_side;
  return out;
}

/// Nodes 0..N−1 at the odometry poses, odometry edges i → i+1.
inline void FillGraph(const SquareLaps& laps, PoseGraph* graph) {
  for (size_t i = 0; i < laps.T_world_odom.size(); ++i)
    graph->AddNode(static_cast<int64_t>(i), NodeKind::kSubmap, laps.T_world_odom[i]);
  for (size_t i = 0; i < laps.T_i_next.size(); ++i)
    graph->AddEdge(i, i + 1, EdgeKind::kOdometry, laps.T_i_next[i], laps.odom_cov);
}

inline Matrix6d LoopCovariance() {
  Matrix6d cov = Matrix6d::Zero();
  cov.diagonal() << Eigen::Vector3d::Constant(0.01 * 0.01), Eigen::Vector3d::Constant(0.03 * 0.03);
  return cov;
}

/// A loop measurement T_a_b = T_gt_a⁻¹·T_gt_b·Exp(n), n ~ N(0, LoopCovariance()), seeded.
inline Eigen::Isometry3d NoisyLoop(const SquareLaps& laps, int a, int b, uint64_t seed) {
  const Matrix6d L = LoopCovariance().llt().matrixL();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Vector6d z;
  for (int k = 0; k < 6; ++k) z(k) = n(rng);
  return laps.T_world_gt[a].inverse() * laps.T_world_gt[b] * ExpSE3(L * z);
}

}  // namespace regolith::slam::testing
