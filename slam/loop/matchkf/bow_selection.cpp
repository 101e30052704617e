#include "slam/loop/matchkf/bow_selection.h"

#include <algorithm>

namespace regolith::slam {

WindowSelection SelectByWindow(const std::vector<double>& scores, int window, double ratio) {
  WindowSelection out;
  if (scores.empty()) return out;
  out.best = static_cast<int>(std::max_element(scores.begin(), scores.end()) - scores.begin());
  out.score = scores[static_cast<size_t>(out.best)];
  if (!(out.score > 0.0)) return out;
  const int half = window / 2;
  const int lo = std::max(0, out.best - half);
  const int hi = std::min(static_cast<int>(scores.size()) - 1, out.best + half);
  out.accepted = true;
  for (int j = lo; j <= hi; ++j) out.accepted = out.accepted && scores[static_cast<size_t>(j)] > ratio * out.score;
  return out;
}

bool GlobalScoreThreshold::Evaluate(double s) {
  s_min_ = count_ == 0 ? s : std::min(s_min_, s);
  s_max_ = count_ == 0 ? s : std::max(s_max_, s);
  ++count_;
  return s > ratio_ * (s_max_ - s_min_) + s_min_;
}

}  // namespace regolith::slam
