// Scenario -> YAML with every value in effect, in the schema scenario_yaml.cpp reads.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "scenarios/scenario_sections.h"
#include "scenarios/scenario_yaml.h"

namespace regolith::scenarios {
namespace {

using Kind = sim::PathSegment::Kind;

/// Shortest decimal that reads back to the same double.
std::string Num(double v) {
  char buf[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
/// Degrees with the fewest digits that convert back to exactly `rad` (30, not 29.999999999999996).
std::string Deg(double rad) {
  char buf[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, rad * 180.0 / M_PI);
    if (std::strtod(buf, nullptr) * M_PI / 180.0 == rad) return buf;
  }
  return Num(rad * 180.0 / M_PI);
}

YAML::Emitter& Vec(YAML::Emitter& out, const double* v, int n) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < n; ++i) out << Num(v[i]);
  return out << YAML::EndSeq;
}

void EmitTerrain(YAML::Emitter& out, const terrain::TerrainConfig& c) {
  out << YAML::Key << "terrain" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "preset" << YAML::Value << terrain::PresetName(c.preset);
  out << YAML::Key << "seed" << YAML::Value << c.seed;
  for (auto [k, v] : {std::pair{"size_m", c.size_m}, {"resolution_m", c.resolution_m},
                      {"relief_m", c.relief_m}, {"relief_wavelength_m", c.relief_wavelength_m},
                      {"roughness", c.roughness}, {"sky_ambient", c.sky_ambient},
                      {"wall_height_m", c.wall_height_m}}) {
    out << YAML::Key << k << YAML::Value << Num(v);
  }
  const auto& cr = c.craters;
  out << YAML::Key << "craters" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << cr.enabled;
  for (auto [k, v] : {std::pair{"sfd_c", cr.sfd_c}, {"sfd_b", cr.sfd_b},
                      {"min_diameter_m", cr.min_diameter_m}, {"max_diameter_m", cr.max_diameter_m},
                      {"depth_ratio", cr.depth_ratio}, {"rim_ratio", cr.rim_ratio},
                      {"freshness_min", cr.freshness_min}}) {
    out << YAML::Key << k << YAML::Value << Num(v);
  }
  out << YAML::EndMap;
  const auto& r = c.rocks;
  out << YAML::Key << "rocks" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << r.enabled;
  out << YAML::Key << "lunar_q" << YAML::Value << r.lunar_q;
  out << YAML::Key << "prototypes" << YAML::Value << r.prototypes;
  out << YAML::Key << "subdivisions" << YAML::Value << r.subdivisions;
  out << YAML::Key << "max_tilt_deg" << YAML::Value << Deg(r.max_tilt_rad);
  for (auto [k, v] : {std::pair{"k", r.k}, {"min_diameter_m", r.min_diameter_m},
                      {"max_diameter_m", r.max_diameter_m}, {"burial", r.burial},
                      {"flattening", r.flattening}, {"albedo_mean", double(r.albedo_mean)},
                      {"albedo_spread", double(r.albedo_spread)}}) {
    out << YAML::Key << k << YAML::Value << Num(v);
  }
  out << YAML::EndMap;
  const auto& a = c.albedo;
  out << YAML::Key << "albedo" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "octaves" << YAML::Value << a.octaves;
  for (auto [k, v] : {std::pair{"mean", a.mean}, {"large_scale_m", a.large_scale_m},
                      {"large_contrast", a.large_contrast}, {"speckle_scale_m", a.speckle_scale_m},
                      {"speckle_contrast", a.speckle_contrast},
                      {"pebble_scale_m", a.pebble_scale_m}, {"pebble_density", a.pebble_density},
                      {"pebble_contrast", a.pebble_contrast}, {"rock_scale_m", a.rock_scale_m},
                      {"rock_contrast", a.rock_contrast}}) {
    out << YAML::Key << k << YAML::Value << Num(v);
  }
  out << YAML::EndMap << YAML::EndMap;
}

void EmitRigRenderImu(YAML::Emitter& out, const Scenario& s) {
  const auto& g = s.rig;
  out << YAML::Key << "rig" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << g.width;
  out << YAML::Key << "height" << YAML::Value << g.height;
  for (auto [k, v] : {std::pair{"fx", g.fx}, {"baseline_m", g.baseline_m}, {"mast_m", g.mast_m},
                      {"k1", g.k1}, {"k2", g.k2}, {"p1", g.p1}, {"p2", g.p2},
                      {"rate_hz", s.camera_rate_hz}}) {
    out << YAML::Key << k << YAML::Value << Num(v);
  }
  out << YAML::Key << "tilt_deg" << YAML::Value << Deg(g.tilt_rad) << YAML::EndMap;
  const auto& r = s.render;
  out << YAML::Key << "render" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "brdf" << YAML::Value << sim::BrdfName(r.brdf);
  out << YAML::Key << "spp" << YAML::Value << r.samples_per_pixel;
  out << YAML::Key << "sensor" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "auto_exposure" << YAML::Value << r.sensor.auto_exposure;
  out << YAML::Key << "noise" << YAML::Value << r.sensor.noise;
  for (auto [k, v] : {std::pair{"exposure", r.sensor.exposure}, {"full_well_e", r.sensor.full_well_e},
                      {"read_noise_e", r.sensor.read_noise_e}, {"gamma", r.sensor.gamma},
                      {"vignetting", r.sensor.vignetting}, {"mtf50_cycles_px", r.sensor.mtf50_cycles_px},
                      {"saturation_time_s", r.sensor.saturation_time_s}, {"min_exposure_s", r.sensor.min_exposure_s},
                      {"max_exposure_s", r.sensor.max_exposure_s},
                      {"exposure_time_constant_s", r.sensor.exposure_time_constant_s}}) {
    out << YAML::Key << k << YAML::Value << Num(v);
  }
  out << YAML::Key << "motion_blur" << YAML::Value << r.sensor.motion_blur;
  out << YAML::Key << "motion_blur_max_taps" << YAML::Value << r.sensor.motion_blur_max_taps;
  out << YAML::EndMap << YAML::EndMap;
  const auto& i = s.imu;
  out << YAML::Key << "imu" << YAML::Value << YAML::BeginMap;
  for (auto [k, v] : {std::pair{"rate_hz", i.rate_hz}, {"gyro_noise_density", i.gyro_noise_density},
                      {"accel_noise_density", i.accel_noise_density},
                      {"gyro_random_walk", i.gyro_random_walk},
                      {"accel_random_walk", i.accel_random_walk}}) {
    out << YAML::Key << k << YAML::Value << Num(v);
  }
  out << YAML::Key << "gyro_bias_init" << YAML::Value;
  Vec(out, i.gyro_bias_init.data(), 3);
  out << YAML::Key << "accel_bias_init" << YAML::Value;
  Vec(out, i.accel_bias_init.data(), 3);
  out << YAML::Key << "noise" << YAML::Value << i.noise << YAML::EndMap;
}

void EmitSegment(YAML::Emitter& out, const sim::PathSegment& g) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << detail::SegmentKindName(g.kind) << YAML::Value;
  if (g.kind == Kind::kWaypoints) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& p : g.waypoints) Vec(out, p.data(), 2);
    out << YAML::EndSeq << YAML::EndMap;
    return;
  }
  out << YAML::Flow << YAML::BeginMap;
  switch (g.kind) {
    case Kind::kLine: out << YAML::Key << "to" << YAML::Value; Vec(out, g.to.data(), 2); break;
    case Kind::kArc:
      out << YAML::Key << "radius_m" << YAML::Value << Num(g.radius_m);
      out << YAML::Key << "angle_deg" << YAML::Value << Deg(g.angle_rad);
      break;
    case Kind::kCircle: case Kind::kFigureEight:
      out << YAML::Key << "center" << YAML::Value; Vec(out, g.center.data(), 2);
      out << YAML::Key << "radius_m" << YAML::Value << Num(g.radius_m);
      out << YAML::Key << "turn" << YAML::Value << (g.clockwise ? "cw" : "ccw");
      break;
    case Kind::kTurnInPlace: out << YAML::Key << "angle_deg" << YAML::Value << Deg(g.angle_rad); break;
    case Kind::kStop: out << YAML::Key << "duration_s" << YAML::Value << Num(g.duration_s); break;
    case Kind::kRevisit:
      out << YAML::Key << "segment" << YAML::Value << g.revisit_segment;
      out << YAML::Key << "lateral_offset_m" << YAML::Value << Num(g.lateral_offset_m);
      out << YAML::Key << "heading_offset_deg" << YAML::Value << Deg(g.heading_offset_rad);
      out << YAML::Key << "reverse" << YAML::Value << g.reverse;
      out << YAML::Key << "cross_angle_deg" << YAML::Value << Deg(g.cross_angle_rad);
      break;
    case Kind::kWaypoints: break;
  }
  out << YAML::EndMap << YAML::EndMap;
}

void EmitPathLighting(YAML::Emitter& out, const Scenario& s) {
  const auto& p = s.path;
  out << YAML::Key << "path" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "start" << YAML::Value;
  Vec(out, p.start.data(), 2);
  out << YAML::Key << "start_heading_deg" << YAML::Value << Deg(p.start_heading_rad);
  out << YAML::Key << "max_yaw_rate_dps" << YAML::Value << Deg(p.max_yaw_rate_rps);
  out << YAML::Key << "max_yaw_accel_dps2" << YAML::Value << Deg(p.max_yaw_accel_rps2);
  for (auto [k, v] : {std::pair{"speed_mps", p.speed_mps}, {"max_accel_mps2", p.max_accel_mps2},
                      {"corner_radius_m", p.corner_radius_m}, {"wheelbase_m", p.wheelbase_m},
                      {"track_m", p.track_m}, {"body_height_m", p.body_height_m},
                      {"smoothing_m", p.smoothing_m}}) {
    out << YAML::Key << k << YAML::Value << Num(v);
  }
  const auto& vib = p.vibration;
  out << YAML::Key << "vibration" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << vib.enabled;
  out << YAML::Key << "roll_pitch_rms_deg" << YAML::Value << Deg(vib.roll_pitch_rms_rad);
  out << YAML::Key << "yaw_rms_deg" << YAML::Value << Deg(vib.yaw_rms_rad);
  for (auto [k, v] : {std::pair{"vertical_rms_m", vib.vertical_rms_m}, {"band_min_hz", vib.band_min_hz},
                      {"band_max_hz", vib.band_max_hz}, {"reference_speed_mps", vib.reference_speed_mps},
                      {"roughness_scale", vib.roughness_scale}}) {
    out << YAML::Key << k << YAML::Value << Num(v);
  }
  out << YAML::Key << "components" << YAML::Value << vib.components << YAML::EndMap;
  out << YAML::Key << "segments" << YAML::Value << YAML::BeginSeq;
  for (const auto& g : p.segments) EmitSegment(out, g);
  out << YAML::EndSeq << YAML::EndMap;
  out << YAML::Key << "lighting" << YAML::Value << YAML::BeginSeq;
  for (const auto& pass : s.lighting) {
    const auto& l = pass.lighting;
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "from_s" << YAML::Value << Num(pass.from_s);
    out << YAML::Key << "sun_azimuth_deg" << YAML::Value << Deg(l.sun_azimuth_rad);
    out << YAML::Key << "sun_elevation_deg" << YAML::Value << Deg(l.sun_elevation_rad);
    out << YAML::Key << "sun_angular_radius_deg" << YAML::Value << Deg(l.sun_angular_radius_rad);
    // The value in effect: a negative sky_ambient means "the terrain preset's" (renderer.h).
    const double sky = l.sky_ambient >= 0.0 ? l.sky_ambient : s.terrain.sky_ambient;
    out << YAML::Key << "sky_ambient" << YAML::Value << Num(sky) << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace

std::string ScenarioToYaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::Comment("regolith scenario with every value in effect (source: " + s.source_file +
                       (s.quick ? ", quick form" : "") + ")");
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  out << YAML::Key << "start_epoch_ns" << YAML::Value << s.start_epoch_ns;
  EmitTerrain(out, s.terrain);
  EmitRigRenderImu(out, s);
  EmitPathLighting(out, s);
  out << YAML::Key << "max_duration_s" << YAML::Value << Num(s.max_duration_s);
  out << YAML::Key << "max_frames" << YAML::Value << s.max_frames;
  out << YAML::Key << "slam" << YAML::Value << (s.slam.IsMap() ? s.slam : YAML::Node(YAML::NodeType::Map));
  out << YAML::Key << "expect" << YAML::Value
      << (s.expect.IsMap() ? s.expect : YAML::Node(YAML::NodeType::Map));
  out << YAML::EndMap;
  if (!out.good()) throw std::logic_error("ScenarioToYaml: emitter error: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

void WriteScenarioYaml(const Scenario& scenario, const std::string& path) {
  std::ofstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot write scenario file");
  file << ScenarioToYaml(scenario);
  if (!file) throw std::runtime_error(path + ": write failed");
}

}  // namespace regolith::scenarios
