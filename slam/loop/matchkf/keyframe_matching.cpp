#include "slam/loop/matchkf/keyframe_matching.h"

#include <limits>
#include <map>

namespace regolith::slam {
namespace {

struct Nearest {
  int index = -1;
  int best = std::numeric_limits<int>::max();
  int second = std::numeric_limits<int>::max();
};

Nearest FindNearest(const bow::Descriptor& d, const std::vector<uint32_t>& candidates,
                    const std::vector<bow::Descriptor>& descriptors) {
  Nearest n;
  for (uint32_t c : candidates) {
    const int distance = bow::Hamming(d, descriptors[c]);
    if (distance < n.best) {
      n.second = n.best;
      n.best = distance;
      n.index = static_cast<int>(c);
    } else if (distance < n.second) {
      n.second = distance;
    }
  }
  return n;
}

}  // namespace

std::vector<Correspondence> MatchKeyframeFeatures(const Keyframe& k0, const KeyframeBow& words0, const Keyframe& k1,
                                                  const KeyframeBow& words1, int max_hamming, double nn_ratio) {
  std::map<int, std::pair<int, int>> by_k0;  // k0 feature -> (k1 feature, distance)
  auto a = words0.direct.begin(), b = words1.direct.begin();
  while (a != words0.direct.end() && b != words1.direct.end()) {
    if (a->first < b->first) {
      ++a;
      continue;
    }
    if (b->first < a->first) {
      ++b;
      continue;
    }
    for (uint32_t f1 : b->second) {
      const Nearest n = FindNearest(words1.descriptors[f1], a->second, words0.descriptors);
      if (n.index < 0 || n.best > max_hamming) continue;
      if (nn_ratio < 1.0 && n.second != std::numeric_limits<int>::max() && n.best >= nn_ratio * n.second) continue;
      auto [it, inserted] = by_k0.try_emplace(n.index, static_cast<int>(f1), n.best);
      if (!inserted && n.best < it->second.second) it->second = {static_cast<int>(f1), n.best};
    }
    ++a;
    ++b;
  }
  std::vector<Correspondence> out;
  for (const auto& [f0, match] : by_k0) {
    const auto& p0 = k0.p_cam[static_cast<size_t>(f0)];
    const auto& p1 = k1.p_cam[static_cast<size_t>(match.first)];
    if (!p0 || !p1) continue;
    Correspondence c;
    c.feature_k0 = f0;
    c.feature_k1 = match.first;
    c.p_k0 = *p0;
    c.p_k1 = *p1;
    const cv::Point2f& pt = k1.keypoints[static_cast<size_t>(match.first)].pt;
    c.uv_k1 = Eigen::Vector2d(pt.x, pt.y);
    c.distance = match.second;
    out.push_back(c);
  }
  return out;
}

}  // namespace regolith::slam
