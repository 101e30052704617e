#include "slam/loop/match3d/correspondences.h"

#include <set>

namespace regolith::slam {

DescriptorMatches MatchDescriptors(const SubmapFeatures& query, const SubmapFeatures& match,
                                   const Match3dConfig& config, bool exact) {
  DescriptorMatches out;
  out.nearest.assign(query.size(), -1);
  if (query.size() == 0 || match.size() == 0 || !match.index) return out;
  auto* data = const_cast<float*>(query.descriptors.data());  // FLANN takes non-const, reads only
  const flann::Matrix<float> queries(data, query.size(), kCshotSize);
  std::vector<std::vector<size_t>> indices;
  std::vector<std::vector<float>> dist2;
  flann::SearchParams params(config.flann_checks);
  params.cores = 0;  // OpenMP over the queries
  if (exact) {
    auto* match_data = const_cast<float*>(match.descriptors.data());
    DescriptorIndex tree(flann::Matrix<float>(match_data, match.size(), kCshotSize),
                         flann::KDTreeSingleIndexParams(15));
    tree.buildIndex();
    params.checks = flann::FLANN_CHECKS_UNLIMITED;
    tree.knnSearch(queries, indices, dist2, 1, params);
  } else {
    match.index->knnSearch(queries, indices, dist2, 1, params);
  }
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i].empty()) continue;
    out.nearest[i] = static_cast<int>(indices[i][0]);
    if (dist2[i][0] <= config.max_descriptor_dist2) {
      out.correspondences->emplace_back(static_cast<int>(indices[i][0]), static_cast<int>(i), dist2[i][0]);
    }
  }
  return out;
}

double Agreement(const DescriptorMatches& a, const DescriptorMatches& b) {
  std::set<int> accepted;  // query keypoints accepted by either search
  for (const auto* m : {&a, &b}) {
    for (const auto& c : *m->correspondences) accepted.insert(c.index_match);
  }
  if (accepted.empty()) return 1.0;
  int same = 0;
  for (int q : accepted) {
    if (a.nearest.at(q) == b.nearest.at(q)) ++same;
  }
  return static_cast<double>(same) / accepted.size();
}

}  // namespace regolith::slam
