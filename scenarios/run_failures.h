#pragma once
// OUT/failures/ of `regolith run` (issue 9): for every pair that should have matched but was
// not recalled, and for every false constraint, per strategy with matchers, a folder
// <strategy>_q<Q>_m<M>/ with the two closest keyframes side by side (keyframes.png), both submap
// clouds in the ground-truth world frame (clouds.ply: query grey 60, match grey 200) and
// why.txt (overlap, prior and its error, the rejection reasons per modality); index.md lists them,
// index.json too (case, strategy, kind, overlap, query, match) for `regolith aggregate`.
#include <string>
#include <vector>

#include "scenarios/run_metrics.h"
#include "scenarios/scenario_run.h"

namespace regolith::scenarios {

/// Writes the failure cases; returns how many. Throws naming a file that cannot be written.
int WriteFailureCases(const ScenarioRunResult& run, const RunEvaluation& evaluation, const std::string& dir);

/// For every accepted keyframe ("kf") constraint of every strategy, a match image in the manner
/// of the paper's Fig. 1: `dir/<strategy>_q<query>_m<match>.png`, the query keyframe left, the
/// match keyframe right, a line between every inlier feature pair (green when the constraint is
/// correct against the ground truth, red when not). Returns the file names written, in order.
std::vector<std::string> WriteKeyframeMatchImages(const ScenarioRunResult& run, const RunEvaluation& evaluation,
                                                  const std::string& dir);

}  // namespace regolith::scenarios
