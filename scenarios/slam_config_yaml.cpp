#include "scenarios/slam_config_yaml.h"

#include <cmath>
#include <fstream>

#include "scenarios/yaml_reader.h"

namespace regolith::scenarios {
namespace {

constexpr double kDeg = M_PI / 180.0;

void ReadDepth(MapReader r, slam::StereoDepthConfig* c) {
  r.Get("min_disparity_px", &c->min_disparity_px, Bound::NonNegative());
  r.Get("num_disparities_px", &c->num_disparities_px, Bound::Closed(16, 512));
  r.Get("block_size_px", &c->block_size_px, Bound::Closed(1, 11));
  r.Get("p1", &c->p1, Bound::NonNegative());
  r.Get("p2", &c->p2, Bound::NonNegative());
  r.Get("uniqueness_ratio_pct", &c->uniqueness_ratio_pct, Bound::Closed(0, 100));
  r.Get("speckle_window_px", &c->speckle_window_px, Bound::NonNegative());
  r.Get("speckle_range_px", &c->speckle_range_px, Bound::NonNegative());
  r.Get("disp12_max_diff_px", &c->disp12_max_diff_px);
  r.Get("pre_filter_cap", &c->pre_filter_cap, Bound::Closed(1, 63));
  r.Get("full_dp", &c->full_dp);
  r.Get("min_range_m", &c->min_range_m, Bound::NonNegative());
  r.Get("max_range_m", &c->max_range_m, Bound::Positive());
  r.Get("cloud_stride_px", &c->cloud_stride_px, Bound::Closed(1, 64));
  r.Finish();
}

void ReadKeyframe(MapReader r, slam::KeyframeConfig* c) {
  r.Get("grid_cols", &c->grid_cols, Bound::Closed(1, 64));
  r.Get("grid_rows", &c->grid_rows, Bound::Closed(1, 64));
  r.Get("max_per_cell", &c->max_per_cell, Bound::Closed(1, 100000));
  r.Get("max_features", &c->max_features, Bound::Closed(1, 100000));
  r.Get("detect_features", &c->detect_features, Bound::Closed(1, 100000));
  r.Get("fast_threshold", &c->fast_threshold, Bound::Closed(1, 255));
  r.Get("pyramid_levels", &c->pyramid_levels, Bound::Closed(1, 16));
  r.Get("pyramid_scale", &c->pyramid_scale, Bound{1.0, 4.0, true, false});
  r.Get("min_depth_m", &c->min_depth_m, Bound::NonNegative());
  r.Get("max_depth_m", &c->max_depth_m, Bound::Positive());
  r.Get("image_scale", &c->image_scale, Bound{0.0, 1.0, true, false});
  r.Finish();
}

void ReadSubmap(MapReader r, slam::SubmapBuilderConfig* c) {
  r.Get("max_path_m", &c->max_path_m, Bound::Positive());
  r.Get("max_position_sigma_m", &c->max_position_sigma_m, Bound::Positive());
  r.GetDeg("max_rotation_sigma_deg", &c->max_rotation_sigma_rad, Bound{0.0, 180.0, true, false});
  r.Get("voxel_leaf_m", &c->voxel_leaf_m, Bound::Positive());
  r.Get("keyframe_translation_m", &c->keyframe_translation_m, Bound::Positive());
  r.GetDeg("keyframe_rotation_deg", &c->keyframe_rotation_rad, Bound{0.0, 180.0, true, false});
  ReadKeyframe(r.Child("keyframe"), &c->keyframe);
  r.Finish();
}

void ReadCandidates(MapReader r, slam::CandidateConfig* c) {
  r.Get("min_separation", &c->min_separation, Bound::Closed(1, 1000000));
  r.Get("match_radius_m", &c->match_radius_m, Bound::Positive());
  r.Get("sigma_scale", &c->sigma_scale, Bound::NonNegative());
  r.Get("max_inflation_m", &c->max_inflation_m, Bound::NonNegative());
  r.Get("min_score", &c->min_score, Bound::Closed(0.0, 1.0));
  r.Finish();
}

void ReadGraph(MapReader r, slam::PoseGraphConfig* c) {
  r.Get("cauchy_scale", &c->cauchy_scale, Bound::Positive());
  r.Get("max_iterations", &c->max_iterations, Bound::Closed(1, 100000));
  r.Get("function_tolerance", &c->function_tolerance, Bound::Positive());
  r.Get("num_threads", &c->num_threads, Bound::Closed(1, 256));
  r.Get("initial_trust_region_radius", &c->initial_trust_region_radius, Bound::Positive());
  r.Finish();
}

void ReadSimulatedOdometry(MapReader r, slam::SimulatedOdometryConfig* c) {
  r.Get("seed", &c->seed);
  r.Get("sigma_yaw_rad_sqrt_m", &c->sigma_yaw_rad_sqrt_m, Bound::NonNegative());
  r.Get("sigma_roll_pitch_rad_sqrt_m", &c->sigma_roll_pitch_rad_sqrt_m, Bound::NonNegative());
  r.Get("sigma_xy_m_sqrt_m", &c->sigma_xy_m_sqrt_m, Bound::NonNegative());
  r.Get("sigma_z_m_sqrt_m", &c->sigma_z_m_sqrt_m, Bound::NonNegative());
  r.Finish();
}

YAML::Node ToYaml(const slam::SimulatedOdometryConfig& o) {
  YAML::Node n;
  n["seed"] = o.seed;
  n["sigma_yaw_rad_sqrt_m"] = o.sigma_yaw_rad_sqrt_m;
  n["sigma_roll_pitch_rad_sqrt_m"] = o.sigma_roll_pitch_rad_sqrt_m;
  n["sigma_xy_m_sqrt_m"] = o.sigma_xy_m_sqrt_m;
  n["sigma_z_m_sqrt_m"] = o.sigma_z_m_sqrt_m;
  return n;
}

YAML::Node ToYaml(const slam::StereoDepthConfig& c) {
  YAML::Node d;
  d["min_disparity_px"] = c.min_disparity_px;
  d["num_disparities_px"] = c.num_disparities_px;
  d["block_size_px"] = c.block_size_px;
  d["p1"] = c.p1;
  d["p2"] = c.p2;
  d["uniqueness_ratio_pct"] = c.uniqueness_ratio_pct;
  d["speckle_window_px"] = c.speckle_window_px;
  d["speckle_range_px"] = c.speckle_range_px;
  d["disp12_max_diff_px"] = c.disp12_max_diff_px;
  d["pre_filter_cap"] = c.pre_filter_cap;
  d["full_dp"] = c.full_dp;
  d["min_range_m"] = c.min_range_m;
  d["max_range_m"] = c.max_range_m;
  d["cloud_stride_px"] = c.cloud_stride_px;
  return d;
}

YAML::Node ToYaml(const slam::KeyframeConfig& k) {
  YAML::Node n;
  n["grid_cols"] = k.grid_cols;
  n["grid_rows"] = k.grid_rows;
  n["max_per_cell"] = k.max_per_cell;
  n["max_features"] = k.max_features;
  n["detect_features"] = k.detect_features;
  n["fast_threshold"] = k.fast_threshold;
  n["pyramid_levels"] = k.pyramid_levels;
  n["pyramid_scale"] = k.pyramid_scale;
  n["min_depth_m"] = k.min_depth_m;
  n["max_depth_m"] = k.max_depth_m;
  n["image_scale"] = k.image_scale;
  return n;
}

YAML::Node ToYaml(const slam::SubmapBuilderConfig& c) {
  YAML::Node m;
  m["max_path_m"] = c.max_path_m;
  m["max_position_sigma_m"] = c.max_position_sigma_m;
  m["max_rotation_sigma_deg"] = c.max_rotation_sigma_rad / kDeg;
  m["voxel_leaf_m"] = c.voxel_leaf_m;
  m["keyframe_translation_m"] = c.keyframe_translation_m;
  m["keyframe_rotation_deg"] = c.keyframe_rotation_rad / kDeg;
  m["keyframe"] = ToYaml(c.keyframe);
  return m;
}

YAML::Node ToYaml(const slam::CandidateConfig& c) {
  YAML::Node n;
  n["min_separation"] = c.min_separation;
  n["match_radius_m"] = c.match_radius_m;
  n["sigma_scale"] = c.sigma_scale;
  n["max_inflation_m"] = c.max_inflation_m;
  n["min_score"] = c.min_score;
  return n;
}

YAML::Node ToYaml(const slam::PoseGraphConfig& c) {
  YAML::Node g;
  g["cauchy_scale"] = c.cauchy_scale;
  g["max_iterations"] = c.max_iterations;
  g["function_tolerance"] = c.function_tolerance;
  g["num_threads"] = c.num_threads;
  g["initial_trust_region_radius"] = c.initial_trust_region_radius;
  return g;
}

}  // namespace

bool SlamSettings::IsValid(std::string* why) const {
  if (odometry != "simulated" && odometry != "vio") {
    if (why) *why = "odometry: '" + odometry + "' is not one of simulated, vio";
    return false;
  }
  std::string local;
  std::string* w = why ? why : &local;
  if (!simulated_odometry.IsValid(w)) {
    *w = "simulated_odometry." + *w;
    return false;
  }
  return pipeline.IsValid(w);
}

void ApplySlamOverrides(const YAML::Node& node, const std::string& file, SlamSettings* s) {
  MapReader r(node, file, "slam");
  r.Get("odometry", &s->odometry);
  if (r.Has("odometry") && s->odometry != "simulated" && s->odometry != "vio") {
    r.Fail("odometry", "'" + s->odometry + "' is not one of simulated, vio");
  }
  std::string matching = slam::ToString(s->pipeline.matching);
  r.Get("matching", &matching);
  try {
    s->pipeline.matching = slam::ParseMatchingStrategy(matching);
  } catch (const std::invalid_argument&) {
    r.Fail("matching", "'" + matching + "' is not one of none, 3d, kf, both");
  }
  ReadSimulatedOdometry(r.Child("simulated_odometry"), &s->simulated_odometry);
  ReadDepth(r.Child("depth"), &s->pipeline.depth);
  ReadSubmap(r.Child("submap"), &s->pipeline.submap);
  ReadCandidates(r.Child("candidates"), &s->pipeline.candidates);
  r.Get("footprint_cell_m", &s->pipeline.footprint_cell_m, Bound::Positive());
  ReadGraph(r.Child("graph"), &s->pipeline.graph);
  r.Get("odometry_sigma_floor", &s->pipeline.odometry_sigma_floor, Bound::Positive());
  r.Finish();
  std::string why;
  if (!s->IsValid(&why)) r.FailHere(why);
}

SlamSettings ReadSlamSettingsFile(const std::string& path, SlamSettings defaults) {
  std::ifstream probe(path);
  if (!probe) throw ScenarioError(path + ": cannot open SLAM config file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  ApplySlamOverrides(root, path, &defaults);
  return defaults;
}

YAML::Node SlamSettingsToYaml(const SlamSettings& s) {
  YAML::Node n;
  n["odometry"] = s.odometry;
  n["matching"] = slam::ToString(s.pipeline.matching);
  n["simulated_odometry"] = ToYaml(s.simulated_odometry);
  n["depth"] = ToYaml(s.pipeline.depth);
  n["submap"] = ToYaml(s.pipeline.submap);
  n["candidates"] = ToYaml(s.pipeline.candidates);
  n["footprint_cell_m"] = s.pipeline.footprint_cell_m;
  n["graph"] = ToYaml(s.pipeline.graph);
  n["odometry_sigma_floor"] = s.pipeline.odometry_sigma_floor;
  return n;
}

}  // namespace regolith::scenarios
