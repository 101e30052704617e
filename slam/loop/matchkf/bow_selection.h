#pragma once
// Paper §IV-B steps 1–2: which keyframe pairs the BoW scores let through.
#include <vector>

namespace regolith::slam {

/// Step 1 for one keyframe of the newer submap: the best keyframe of the older one.
struct WindowSelection {
  int best = -1;          ///< index of the best-scoring keyframe (−1 when there is none)
  double score = 0.0;     ///< its score s [-]
  bool accepted = false;  ///< every existing neighbour in the window scores > ratio · s
};

/// §IV-B window-of-3 check: `scores[j]` is the score against the older submap's keyframe j (in
/// time order). The best is kept only if the scores in a window of `window` keyframes centred
/// on it (those that exist) all exceed `ratio` times the maximum. A best score of 0 is never kept.
WindowSelection SelectByWindow(const std::vector<double>& scores, int window, double ratio);

/// Step 2: a threshold over all evaluations so far (kept per matcher instance).
class GlobalScoreThreshold {
 public:
  explicit GlobalScoreThreshold(double ratio) : ratio_(ratio) {}
  /// Adds `s` to the evaluations, then accepts iff s > ratio·(s_max − s_min) + s_min over all
  /// evaluations including this one (so the very first one, with no spread yet, is rejected).
  bool Evaluate(double s);
  int count() const { return count_; }
  double s_min() const { return s_min_; }
  double s_max() const { return s_max_; }

 private:
  double ratio_;
  int count_ = 0;
  double s_min_ = 0.0;
  double s_max_ = 0.0;
};

}  // namespace regolith::slam
