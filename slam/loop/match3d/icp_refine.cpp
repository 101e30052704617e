#include "slam/loop/match3d/icp_refine.h"

#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/icp_nl.h>

#include <algorithm>
#include <cmath>

namespace regolith::slam {
namespace {

using PointCloudN = pcl::PointCloud<pcl::PointNormal>;

// The two registrations, with their iteration count opened.
class Gicp : public pcl::GeneralizedIterativeClosestPoint<pcl::PointNormal, pcl::PointNormal> {
 public:
  int iterations() const { return nr_iterations_; }
  /// PCL GICP's own covariance computation, with its default neighbours and epsilon.
  std::shared_ptr<GicpCovariances> Covariances(const PointCloudN::ConstPtr& cloud, const IcpTree::Ptr& tree) {
    auto covariances = std::make_shared<GicpCovariances>();
    computeCovariances<pcl::PointNormal>(cloud, tree, *covariances);
    return covariances;
  }
  int neighbours() const { return k_correspondences_; }
  // PCL's transformation epsilon: GICP compares each translation element's change with it [m].
  void SetEpsilon(double epsilon_m) { setTransformationEpsilon(epsilon_m); }
};

class PointToPlane : public pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> {
 public:
  int iterations() const { return nr_iterations_; }
  // Its convergence criteria compare the squared translation change [m²].
  void SetEpsilon(double epsilon_m) { setTransformationEpsilon(epsilon_m * epsilon_m); }
};

template <class Registration>
void SetClouds(Registration& reg, const SubmapFeatures& query, const SubmapFeatures& match) {
  reg.setInputSource(match.icp_cloud);
  reg.setInputTarget(query.icp_cloud);
  reg.setSearchMethodTarget(query.icp_tree, /*force_no_recompute=*/true);
  reg.setSearchMethodSource(match.icp_tree, /*force_no_recompute=*/true);
}

void SetClouds(Gicp& reg, const SubmapFeatures& query, const SubmapFeatures& match) {
  SetClouds<pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal>>(reg, query, match);
  if (query.gicp_covariances) reg.setTargetCovariances(query.gicp_covariances);  // after the clouds
  if (match.gicp_covariances) reg.setSourceCovariances(match.gicp_covariances);
}

template <class Registration>
bool Align(Registration& reg, const SubmapFeatures& query, const SubmapFeatures& match, const Eigen::Isometry3d& T_init,
           const Match3dConfig& config, Eigen::Isometry3d* T_out, int* iterations) {
  SetClouds(reg, query, match);
  reg.setMaxCorrespondenceDistance(config.icp_max_corr_m);
  reg.setMaximumIterations(config.icp_iterations);
  reg.SetEpsilon(config.icp_epsilon_m);
  reg.setEuclideanFitnessEpsilon(1e-8);
  PointCloudN aligned;
  reg.align(aligned, T_init.matrix().cast<float>());
  *iterations = reg.iterations();
  const Eigen::Matrix4d M = reg.getFinalTransformation().template cast<double>();
  if (!reg.hasConverged() || !M.allFinite()) return false;
  const Eigen::Quaterniond q(M.topLeftCorner<3, 3>());
  T_out->linear() = q.normalized().toRotationMatrix();
  T_out->translation() = M.topRightCorner<3, 1>();
  return true;
}

// Overlap, fitness and the Hessian covariance at T (see the header for the derivation).
void Evaluate(const SubmapFeatures& query, const SubmapFeatures& match, const Match3dConfig& config, IcpResult* r) {
  const IcpTree& tree = *query.icp_tree;
  const Eigen::Matrix3d R = r->T_query_match.linear();
  Matrix6d H = Matrix6d::Zero();
  double sum_abs = 0.0, sum_sq = 0.0;
  std::vector<int> nn(1);
  std::vector<float> d2(1);
  for (const auto& pm : match.icp_cloud->points) {
    const Eigen::Vector3d p = pm.getVector3fMap().cast<double>();
    const Eigen::Vector3d p_query = r->T_query_match * p;
    pcl::PointNormal s;
    s.getVector3fMap() = p_query.cast<float>();
    if (tree.nearestKSearch(s, 1, nn, d2) != 1 || d2[0] > config.overlap_dist_m * config.overlap_dist_m) continue;
    const auto& q = (*query.icp_cloud)[nn[0]];
    const Eigen::Vector3d n = q.getNormalVector3fMap().cast<double>();
    const double res = n.dot(p_query - q.getVector3fMap().cast<double>());
    Eigen::Matrix<double, 1, 6> J;
    J << -(n.transpose() * R * Hat(p)), n.transpose() * R;
    H += J.transpose() * J;
    sum_abs += std::abs(res);
    sum_sq += res * res;
    ++r->overlapping;
  }
  const size_t smaller = std::min(query.icp_cloud->size(), match.icp_cloud->size());
  r->overlap = smaller == 0 ? 0.0 : std::min(1.0, static_cast<double>(r->overlapping) / smaller);
  if (r->overlapping <= 6) return;
  r->fitness_m = sum_abs / r->overlapping;
  const double var = std::max(sum_sq / (r->overlapping - 6), 1e-12);
  constexpr double kSigmaMax = 10.0;  // [rad, m]
  const Matrix6d info = H / var + Matrix6d::Identity() / (kSigmaMax * kSigmaMax);
  r->cov = info.ldlt().solve(Matrix6d::Identity());
  r->cov = 0.5 * (r->cov + r->cov.transpose());
  const double fr = config.cov_floor_rad, ft = config.cov_floor_m;
  r->cov.diagonal() += (Vector6d() << fr * fr, fr * fr, fr * fr, ft * ft, ft * ft, ft * ft).finished();
}

}  // namespace

void PrepareIcpSearch(SubmapFeatures* f, const Match3dConfig& config) {
  f->icp_tree.reset();
  f->gicp_covariances.reset();
  if (!f->icp_cloud || f->icp_cloud->empty()) return;
  f->icp_tree.reset(new IcpTree);
  f->icp_tree->setInputCloud(f->icp_cloud);
  Gicp estimator;
  // Fewer points than GICP's neighbours: GICP reports that itself, per pair, as before.
  if (config.icp == "gicp" && static_cast<int>(f->icp_cloud->size()) >= estimator.neighbours())
    f->gicp_covariances = estimator.Covariances(f->icp_cloud, f->icp_tree);
}

IcpResult RefineIcp(const SubmapFeatures& query, const SubmapFeatures& match, const Eigen::Isometry3d& T_init,
                    const Match3dConfig& config) {
  IcpResult r;
  r.T_query_match = T_init;
  if (query.icp_cloud->size() < 10 || match.icp_cloud->size() < 10) return r;
  if (!query.icp_tree || !match.icp_tree) return r;  // PrepareIcpSearch was not run
  if (config.icp == "gicp") {
    Gicp gicp;
    r.converged = Align(gicp, query, match, T_init, config, &r.T_query_match, &r.iterations);
  } else {
    PointToPlane icp;
    r.converged = Align(icp, query, match, T_init, config, &r.T_query_match, &r.iterations);
  }
  if (r.converged) Evaluate(query, match, config, &r);
  return r;
}

}  // namespace regolith::slam
