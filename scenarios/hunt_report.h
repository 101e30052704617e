#pragma once
// A hunt's outputs (issue 34), from the spec, the result and the point folders:
//   OUT/hunt.json        the spec, every point (phase, values, verdict) and the shrunk failures
//   OUT/samples.csv      one row per point and strategy under test: values, recall, failures
//   OUT/boundary.csv     per key and strategy: where recall falls below 0.5, lo, hi, samples
//   OUT/failures/<id>/   scenario.yaml (the shrunk failure, ready to run: every value in effect,
//                        a comment naming the key changes that matter and the reason, an
//                        `expect:` block stating the failing property), failure.json, and the
//                        shrunk run's report.json, report.md and failures/ evidence
//   OUT/hunt.md          all of it as Markdown, with the plots of tools/plot_hunt.py
#include <string>
#include <vector>

#include "scenarios/hunt.h"
#include "scenarios/hunt_run.h"
#include "scenarios/hunt_search.h"

namespace regolith::scenarios {

/// One row of the boundary table.
struct BoundaryRow {
  std::string key;
  std::string strategy;
  BoundaryEstimate estimate;
};

/// Per key and strategy under test: the boundary of recall 0.5 over every point whose strategy
/// had loops that should match (recall is undefined without them). A categorical key (a terrain
/// seed) has no order, so no boundary: it gets no row.
std::vector<BoundaryRow> HuntBoundaries(const HuntSpec& spec, const HuntResult& result);

/// The shrunk failure's scenario file: the header comment, then the point with `expect:`.
std::string ShrunkScenarioYaml(const HuntSpec& spec, const HuntResult& result, const ShrunkFailure& f,
                               int max_skipped_frames);

/// Writes hunt.json, samples.csv, boundary.csv and failures/<id>/ into `out` (points/ exists).
void WriteHuntResults(const HuntSpec& spec, const HuntResult& result, const std::string& out, int max_skipped_frames);
/// Writes OUT/hunt.md (after the plotting script drew the PNGs it links).
void WriteHuntMarkdown(const HuntSpec& spec, const HuntResult& result, const std::string& out, int budget);

}  // namespace regolith::scenarios
