#pragma once
// The SLAM settings of a run, read from a scenario's `slam:` block or a `--config` file, and
// written back with every value in effect (OUT/config.yaml). YAML stays at the edge: the SLAM
// core only sees the structs. Reader, writer, validation and the docs table
// (scenarios/README.md, `regolith config --docs`) all come from the structs' VisitFields.
#include <yaml-cpp/yaml.h>

#include <string>

#include "slam/frontend/simulated_odometry.h"
#include "slam/frontend/vio/vio_config.h"
#include "slam/pipeline/pipeline_config.h"

namespace regolith::scenarios {

struct SlamSettings {
  std::string odometry = "simulated";             ///< "simulated" | "vio"
  slam::SimulatedOdometryConfig simulated_odometry;  ///< drift model of SimulatedOdometry
  slam::VioConfig vio;                            ///< the stereo VIO (odometry: vio)
  slam::PipelineConfig pipeline;                  ///< every stage of slam::Pipeline
  /// The pipeline's fields sit at the root of `slam:` (slam.submap.max_path_m).
  template <class V>
  void VisitFields(V& v) {
    v.Choice("odometry", odometry, {"simulated", "vio"}, "odometry source: SimulatedOdometry (ground truth + drift) or the stereo VIO");
    v.Sub("simulated_odometry", simulated_odometry);
    v.Sub("vio", vio);
    pipeline.VisitFields(v);
  }
  bool IsValid(std::string* why) const;  ///< = config::Validate + the pipeline's cross-field checks
};

/// Applies the overrides in `node` (a map; null = none) to *settings. Unknown keys, wrong
/// types and out-of-range values throw ScenarioError "file:line: slam.key: ...".
void ApplySlamOverrides(const YAML::Node& node, const std::string& file, SlamSettings* settings);
/// Reads a YAML file whose root is the `slam:` map; throws naming the file if missing.
SlamSettings ReadSlamSettingsFile(const std::string& path, SlamSettings defaults = {});
/// Every value in effect, in the same key layout the parser accepts (angles in degrees).
YAML::Node SlamSettingsToYaml(const SlamSettings& settings);
/// The Markdown table of every `slam:` key (unit, bounds, default, doc) of scenarios/README.md.
std::string SlamSettingsDocsTable();

}  // namespace regolith::scenarios
