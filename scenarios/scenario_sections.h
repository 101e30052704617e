#pragma once
// Parsers of the scenario's sections (internal to scenarios/; see scenario_yaml.h).
#include "scenarios/scenario.h"
#include "scenarios/yaml_reader.h"

namespace regolith::scenarios::detail {

terrain::TerrainConfig ParseTerrain(MapReader map, uint64_t scenario_seed);
void ParseRig(MapReader map, sim::StereoRigConfig* rig, double* rate_hz);
sim::RenderConfig ParseRender(MapReader map, uint64_t seed);
sim::ImuConfig ParseImu(MapReader map);
sim::PathConfig ParsePath(MapReader map);
std::vector<LightingPass> ParseLighting(const std::string& file, const YAML::Node& node,
                                        int fallback_line);

/// YAML name of a segment kind ("line", "arc", ...).
std::string SegmentKindName(sim::PathSegment::Kind kind);

}  // namespace regolith::scenarios::detail
