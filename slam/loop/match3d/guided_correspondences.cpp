#include "slam/loop/match3d/guided_correspondences.h"

#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "slam/loop/match3d/chi_square.h"

namespace regolith::slam {
namespace {

/// A match keypoint carried into the query frame by the prior, with its gate.
struct Predicted {
  Eigen::Vector3d position;   ///< T·p_m [m]
  Eigen::Matrix3d info;       ///< S_m⁻¹ [1/m²]
  double radius2 = 0.0;       ///< bound of the gate: χ²·λmax(S_m) ≤ χ²·trace(S_m) [m²]
};

std::vector<Predicted> PredictMatchKeypoints(const SubmapFeatures& match, const UncertainPose& prior,
                                             const Match3dConfig& config, double chi2) {
  const double s2 = config.hypothesis_sigma_m * config.hypothesis_sigma_m;
  std::vector<Predicted> out;
  out.reserve(match.size());
  for (const auto& k : *match.keypoints) {
    const Eigen::Vector3d p = k.getVector3fMap().cast<double>();
    const Eigen::Matrix3d S = PointCovarianceUnderPrior(prior, p) + s2 * Eigen::Matrix3d::Identity();
    out.push_back({prior.T * p, S.inverse(), chi2 * S.trace()});
  }
  return out;
}

float DescriptorDistance2(const float* a, const float* b) {
  float d2 = 0.0f;
  for (int i = 0; i < kCshotSize; ++i) {
    const float d = a[i] - b[i];
    d2 += d * d;
  }
  return d2;
}

}  // namespace

Eigen::Matrix3d PointCovarianceUnderPrior(const UncertainPose& prior, const Eigen::Vector3d& p_match) {
  const Eigen::Matrix3d R = prior.T.linear();
  Eigen::Matrix<double, 3, 6> J;
  J.leftCols<3>() = -R * Hat(p_match);
  J.rightCols<3>() = R;
  return J * prior.cov * J.transpose();
}

DescriptorMatches MatchDescriptorsGuided(const SubmapFeatures& query, const SubmapFeatures& match,
                                         const UncertainPose& prior, const Match3dConfig& config) {
  DescriptorMatches out;
  out.nearest.assign(query.size(), -1);
  // A prior without a finite pose and covariance gates nothing in: no correspondences.
  if (query.size() == 0 || match.size() == 0 || !prior.T.matrix().allFinite() || !prior.cov.allFinite()) return out;
  const double chi2 = ChiSquare3Quantile(config.prior_quantile);
  const std::vector<Predicted> predicted = PredictMatchKeypoints(match, prior, config, chi2);
  pcl::PointCloud<pcl::PointXYZ>::Ptr positions(new pcl::PointCloud<pcl::PointXYZ>);
  double max_radius2 = 0.0;
  for (const Predicted& p : predicted) {
    positions->push_back(pcl::PointXYZ(static_cast<float>(p.position.x()), static_cast<float>(p.position.y()),
                                       static_cast<float>(p.position.z())));
    max_radius2 = std::max(max_radius2, p.radius2);
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(positions);
  std::vector<int> candidates;
  std::vector<float> square_distances;
  for (size_t i = 0; i < query.size(); ++i) {
    const Eigen::Vector3d x = (*query.keypoints)[i].getVector3fMap().cast<double>();
    tree.radiusSearch(pcl::PointXYZ(static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z())),
                      std::sqrt(max_radius2), candidates, square_distances);
    float best = std::numeric_limits<float>::infinity();
    int best_j = -1;
    for (int j : candidates) {
      const Eigen::Vector3d e = x - predicted[j].position;
      if (e.dot(predicted[j].info * e) > chi2) continue;
      const float d2 = DescriptorDistance2(&query.descriptors[i * kCshotSize], &match.descriptors[j * kCshotSize]);
      if (d2 < best || (d2 == best && j < best_j)) best = d2, best_j = j;
    }
    if (best_j < 0) continue;
    out.nearest[i] = best_j;
    if (best <= config.max_descriptor_dist2) out.correspondences->emplace_back(best_j, static_cast<int>(i), best);
  }
  return out;
}

}  // namespace regolith::slam
