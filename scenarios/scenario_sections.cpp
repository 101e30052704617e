// Section parsers: YAML (degrees, friendly names) -> config structs (SI, radians).
#include "scenarios/scenario_sections.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace regolith::scenarios::detail {
namespace {

using Kind = sim::PathSegment::Kind;

/// Shortest round-trip text of a number, for messages.
std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Reads a sweep angle that must be non-zero (arc, turn in place; PathConfig::IsValid).
void GetNonZeroDeg(MapReader& m, const std::string& key, double* out_rad) {
  m.GetDeg(key, out_rad, Bound::Closed(-3600.0, 3600.0));
  if (!m.Has(key)) m.FailHere("missing key '" + key + "'");
  if (*out_rad == 0.0) m.Fail(key, "0 must be non-zero");
}

/// (lo, hi), open at both ends.
Bound Open(double lo, double hi) { return {lo, hi, true, true}; }
// The bounds below mirror TerrainConfig / StereoRigConfig / RenderConfig::IsValid, so that an
// out-of-range value fails here, naming its own line, rather than later at the file's first line.

void ParseCraters(MapReader m, terrain::CraterConfig* c) {
  m.Get("enabled", &c->enabled);
  m.Get("sfd_c", &c->sfd_c, Bound::Positive());
  m.Get("sfd_b", &c->sfd_b, Bound::Positive());
  m.Get("min_diameter_m", &c->min_diameter_m, Bound::Positive());
  m.Get("max_diameter_m", &c->max_diameter_m, Bound::Positive());
  m.Get("depth_ratio", &c->depth_ratio, Open(0.0, 0.5));
  m.Get("rim_ratio", &c->rim_ratio, Bound{0.0, 0.5, false, true});
  m.Get("freshness_min", &c->freshness_min, Bound{0.0, 1.0, true, false});
  m.Finish();
  if (m.Has("rim_ratio") && !(c->rim_ratio < c->depth_ratio)) {
    m.Fail("rim_ratio", Num(c->rim_ratio) + " must be < depth_ratio (" + Num(c->depth_ratio) + ")");
  }
  if (m.Has("max_diameter_m") && !(c->max_diameter_m > c->min_diameter_m)) {
    m.Fail("max_diameter_m", Num(c->max_diameter_m) + " must be > min_diameter_m (" +
                                 Num(c->min_diameter_m) + ")");
  }
}

void ParseRocks(MapReader m, terrain::RockConfig* r) {
  m.Get("enabled", &r->enabled);
  m.Get("k", &r->k, Open(0.0, 1.0));
  m.Get("lunar_q", &r->lunar_q);
  m.Get("min_diameter_m", &r->min_diameter_m, Bound::Positive());
  m.Get("max_diameter_m", &r->max_diameter_m, Bound::Positive());
  m.Get("prototypes", &r->prototypes, Bound{1, 1000});
  m.Get("burial", &r->burial, Bound{0.0, 1.0, false, true});
  m.Get("flattening", &r->flattening, Bound::Positive());
  m.Get("albedo_mean", &r->albedo_mean, Bound{0.0, 1.0, true, false});
  m.Get("albedo_spread", &r->albedo_spread, Bound::NonNegative());
  m.Get("subdivisions", &r->subdivisions, Bound{0, 4});
  m.GetDeg("max_tilt_deg", &r->max_tilt_rad, Bound::Closed(0.0, 90.0));
  m.Finish();
  if (m.Has("max_diameter_m") && !(r->max_diameter_m > r->min_diameter_m)) {
    m.Fail("max_diameter_m", Num(r->max_diameter_m) + " must be > min_diameter_m (" +
                                 Num(r->min_diameter_m) + ")");
  }
}

void ParseAlbedo(MapReader m, terrain::AlbedoConfig* a) {
  m.Get("mean", &a->mean, Bound{0.0, 1.0, true, false});
  m.Get("large_scale_m", &a->large_scale_m, Bound::Positive());
  m.Get("large_contrast", &a->large_contrast, Bound::NonNegative());
  m.Get("octaves", &a->octaves, Bound{1, 16});
  m.Get("speckle_scale_m", &a->speckle_scale_m, Bound::Positive());
  m.Get("speckle_contrast", &a->speckle_contrast, Bound::NonNegative());
  m.Get("pebble_scale_m", &a->pebble_scale_m, Bound::Positive());
  m.Get("pebble_density", &a->pebble_density, Bound::Closed(0.0, 1.0));
  m.Get("pebble_contrast", &a->pebble_contrast, Bound::NonNegative());
  m.Get("rock_scale_m", &a->rock_scale_m, Bound::Positive());
  m.Get("rock_contrast", &a->rock_contrast, Bound::NonNegative());
  m.Finish();
}

Eigen::Vector2d RequireVector2(MapReader& m, const std::string& key) {
  if (!m.Has(key)) m.FailHere("missing key '" + key + "'");
  Eigen::Vector2d v;
  m.Get(key, &v);
  return v;
}

void ParseSegmentBody(MapReader m, Kind kind, int index, sim::PathSegment* s) {
  switch (kind) {
    case Kind::kLine: s->to = RequireVector2(m, "to"); break;
    case Kind::kArc:  // a tangent arc from the current pose: radius and sweep (+ = left)
      m.Get("radius_m", &s->radius_m, Bound::Positive());
      GetNonZeroDeg(m, "angle_deg", &s->angle_rad);
      break;
    case Kind::kCircle: case Kind::kFigureEight: {
      s->center = RequireVector2(m, "center");
      m.Get("radius_m", &s->radius_m, Bound::Positive());
      std::string turn = s->clockwise ? "cw" : "ccw";
      m.Get("turn", &turn);
      if (turn != "cw" && turn != "ccw") m.Fail("turn", "'" + turn + "' must be cw or ccw");
      s->clockwise = turn == "cw";
      break;
    }
    case Kind::kTurnInPlace: GetNonZeroDeg(m, "angle_deg", &s->angle_rad); break;
    case Kind::kStop: m.Get("duration_s", &s->duration_s, Bound::Positive()); break;
    case Kind::kRevisit:
      m.Get("segment", &s->revisit_segment, Bound{0.0, index - 1.0});
      if (!m.Has("segment")) m.FailHere("missing key 'segment' (index of an earlier segment)");
      m.Get("lateral_offset_m", &s->lateral_offset_m);
      m.GetDeg("heading_offset_deg", &s->heading_offset_rad, Bound::Closed(-180.0, 180.0));
      m.Get("reverse", &s->reverse);
      m.GetDeg("cross_angle_deg", &s->cross_angle_rad, Bound::Closed(-180.0, 180.0));
      break;
    case Kind::kWaypoints: break;
  }
  m.Finish();
}

sim::PathSegment ParseSegment(const std::string& file, const YAML::Node& node, int fallback,
                              const std::string& path, int index) {
  if (!node.IsMap() || node.size() != 1) {
    FailAt(file, node, fallback, path,
           "a segment is a map with exactly one of line, arc, circle, figure_eight, "
           "turn_in_place, stop, revisit, waypoints");
  }
  const std::string name = node.begin()->first.Scalar();
  const YAML::Node body = node.begin()->second;
  static const std::pair<const char*, Kind> kKinds[] = {
      {"line", Kind::kLine}, {"arc", Kind::kArc}, {"circle", Kind::kCircle},
      {"figure_eight", Kind::kFigureEight}, {"turn_in_place", Kind::kTurnInPlace},
      {"stop", Kind::kStop}, {"revisit", Kind::kRevisit}, {"waypoints", Kind::kWaypoints}};
  sim::PathSegment s;
  bool found = false;
  for (const auto& [n, k] : kKinds) {
    if (name == n) s.kind = k, found = true;
  }
  if (!found) FailAt(file, node.begin()->first, fallback, path, "unknown segment type '" + name + "'");
  const int line = LineOf(node, fallback);
  if (s.kind == Kind::kWaypoints) {
    if (!body.IsSequence() || body.size() < 1) {
      FailAt(file, body, line, path + ".waypoints", "must be a list of [x, y] points");
    }
    for (size_t i = 0; i < body.size(); ++i) {
      s.waypoints.push_back(NodeAsVector2(file, body[i], line,
                                          path + ".waypoints[" + std::to_string(i) + "]"));
    }
    return s;
  }
  ParseSegmentBody(MapReader(body, file, path + "." + name, line), s.kind, index, &s);
  return s;
}

}  // namespace

std::string SegmentKindName(Kind kind) {
  switch (kind) {
    case Kind::kLine: return "line";
    case Kind::kArc: return "arc";
    case Kind::kCircle: return "circle";
    case Kind::kFigureEight: return "figure_eight";
    case Kind::kTurnInPlace: return "turn_in_place";
    case Kind::kStop: return "stop";
    case Kind::kRevisit: return "revisit";
    case Kind::kWaypoints: return "waypoints";
  }
  return "?";
}

terrain::TerrainConfig ParseTerrain(MapReader m, uint64_t scenario_seed) {
  std::string preset_name = "etna";
  m.Get("preset", &preset_name);
  terrain::Preset preset;
  try {
    preset = terrain::ParsePreset(preset_name);
  } catch (const std::exception&) {
    m.Fail("preset", "'" + preset_name + "' must be one of lab, etna, lunar, mars");
  }
  uint64_t seed = scenario_seed;
  m.Get("seed", &seed);
  double size_m = 40.0;
  m.Get("size_m", &size_m, Bound::Positive());
  terrain::TerrainConfig c = terrain::MakePresetConfig(preset, seed, size_m);
  m.Get("resolution_m", &c.resolution_m, Bound::Positive());
  m.Get("relief_m", &c.relief_m, Bound::NonNegative());
  m.Get("relief_wavelength_m", &c.relief_wavelength_m, Bound::Positive());
  m.Get("roughness", &c.roughness, Open(0.0, 1.0));
  m.Get("sky_ambient", &c.sky_ambient, Bound::NonNegative());
  m.Get("wall_height_m", &c.wall_height_m, Bound::NonNegative());
  ParseCraters(m.Child("craters"), &c.craters);
  ParseRocks(m.Child("rocks"), &c.rocks);
  ParseAlbedo(m.Child("albedo"), &c.albedo);
  m.Finish();
  if (c.resolution_m * 4 > c.size_m) m.Fail("resolution_m", "must be well below size_m");
  return c;
}

void ParseRig(MapReader m, sim::StereoRigConfig* rig, double* rate_hz) {
  m.Get("width", &rig->width, Bound{8, 16384});
  m.Get("height", &rig->height, Bound{8, 16384});
  m.Get("fx", &rig->fx, Bound::Positive());
  m.Get("baseline_m", &rig->baseline_m, Bound::Positive());
  m.Get("mast_m", &rig->mast_m, Bound::NonNegative());
  constexpr double kMaxTiltDeg = 1.5 * 180.0 / M_PI;  // |tilt| < 1.5 rad
  m.GetDeg("tilt_deg", &rig->tilt_rad, Open(-kMaxTiltDeg, kMaxTiltDeg));
  m.Get("k1", &rig->k1, Open(-1.0, 1.0));
  m.Get("k2", &rig->k2, Open(-1.0, 1.0));
  m.Get("p1", &rig->p1, Open(-0.1, 0.1));
  m.Get("p2", &rig->p2, Open(-0.1, 0.1));
  m.Get("rate_hz", rate_hz, Bound::Positive());
  m.Finish();
}

sim::RenderConfig ParseRender(MapReader m, uint64_t seed) {
  sim::RenderConfig c;
  c.seed = seed;
  std::string brdf = sim::BrdfName(c.brdf);
  m.Get("brdf", &brdf);
  try {
    c.brdf = sim::ParseBrdf(brdf);
  } catch (const std::exception&) {
    m.Fail("brdf", "'" + brdf + "' must be one of lambert, oren_nayar, lommel_seeliger, hapke");
  }
  m.Get("spp", &c.samples_per_pixel, Bound{1, 64});
  const int side = static_cast<int>(std::lround(std::sqrt(c.samples_per_pixel)));
  if (side * side != c.samples_per_pixel) m.Fail("spp", std::to_string(c.samples_per_pixel) + " must be a square: 1, 4, 9, ... 64");
  MapReader s = m.Child("sensor");
  s.Get("auto_exposure", &c.sensor.auto_exposure);
  s.Get("exposure", &c.sensor.exposure, Bound::Positive());
  s.Get("full_well_e", &c.sensor.full_well_e, Bound::Positive());
  s.Get("read_noise_e", &c.sensor.read_noise_e, Bound::NonNegative());
  s.Get("gamma", &c.sensor.gamma, Bound::Positive());
  s.Get("vignetting", &c.sensor.vignetting, Bound::Closed(0.0, 1.0));
  s.Get("noise", &c.sensor.noise);
  s.Get("mtf50_cycles_px", &c.sensor.mtf50_cycles_px, Bound::Closed(0.0, 0.5));
  s.Get("saturation_time_s", &c.sensor.saturation_time_s, Bound::Positive());
  s.Get("min_exposure_s", &c.sensor.min_exposure_s, Bound::Positive());
  s.Get("max_exposure_s", &c.sensor.max_exposure_s, Bound::Closed(1e-6, 1.0));
  s.Get("exposure_time_constant_s", &c.sensor.exposure_time_constant_s, Bound::NonNegative());
  s.Get("motion_blur", &c.sensor.motion_blur);
  s.Get("motion_blur_max_taps", &c.sensor.motion_blur_max_taps, Bound{2, 256});
  s.Finish();
  m.Finish();
  return c;
}

sim::ImuConfig ParseImu(MapReader m) {
  sim::ImuConfig c;
  m.Get("rate_hz", &c.rate_hz, Bound::Positive());
  m.Get("gyro_noise_density", &c.gyro_noise_density, Bound::NonNegative());
  m.Get("accel_noise_density", &c.accel_noise_density, Bound::NonNegative());
  m.Get("gyro_random_walk", &c.gyro_random_walk, Bound::NonNegative());
  m.Get("accel_random_walk", &c.accel_random_walk, Bound::NonNegative());
  m.Get("gyro_bias_init", &c.gyro_bias_init);
  m.Get("accel_bias_init", &c.accel_bias_init);
  m.Get("noise", &c.noise);
  m.Finish();
  return c;
}

sim::PathConfig ParsePath(MapReader m) {
  sim::PathConfig c;
  m.Get("start", &c.start);
  m.GetDeg("start_heading_deg", &c.start_heading_rad, Bound::Closed(-360.0, 360.0));
  m.Get("speed_mps", &c.speed_mps, Bound::Positive());
  m.Get("max_accel_mps2", &c.max_accel_mps2, Bound::Positive());
  m.GetDeg("max_yaw_rate_dps", &c.max_yaw_rate_rps, Bound::Positive());
  m.GetDeg("max_yaw_accel_dps2", &c.max_yaw_accel_rps2, Bound::Positive());
  m.Get("corner_radius_m", &c.corner_radius_m, Bound::NonNegative());
  m.Get("wheelbase_m", &c.wheelbase_m, Bound::Positive());
  m.Get("track_m", &c.track_m, Bound::Positive());
  m.Get("body_height_m", &c.body_height_m, Bound::NonNegative());
  m.Get("smoothing_m", &c.smoothing_m, Bound::Positive());
  MapReader v = m.Child("vibration");  // ride vibration (sim/motion/vibration.h)
  v.Get("enabled", &c.vibration.enabled);
  v.GetDeg("roll_pitch_rms_deg", &c.vibration.roll_pitch_rms_rad, Bound::Closed(0.0, 5.0));
  v.GetDeg("yaw_rms_deg", &c.vibration.yaw_rms_rad, Bound::Closed(0.0, 5.0));
  v.Get("vertical_rms_m", &c.vibration.vertical_rms_m, Bound::Closed(0.0, 0.1));
  v.Get("band_min_hz", &c.vibration.band_min_hz, Bound::Positive());
  v.Get("band_max_hz", &c.vibration.band_max_hz, Bound::Closed(1e-3, 100.0));
  v.Get("reference_speed_mps", &c.vibration.reference_speed_mps, Bound::Positive());
  v.Get("roughness_scale", &c.vibration.roughness_scale, Bound::NonNegative());
  v.Get("components", &c.vibration.components, Bound{1, 1024});
  if (!(c.vibration.band_max_hz > c.vibration.band_min_hz))
    v.Fail("band_max_hz", "must be > band_min_hz (" + std::to_string(c.vibration.band_min_hz) + ")");
  v.Finish();
  const YAML::Node segments = m.Raw("segments");
  if (!segments.IsDefined() || !segments.IsSequence() || segments.size() == 0) {
    m.Fail("segments", "must be a non-empty list of path segments");
  }
  for (size_t i = 0; i < segments.size(); ++i) {
    c.segments.push_back(ParseSegment(m.file(), segments[i], m.LineOf("segments"),
                                      m.KeyPath("segments") + "[" + std::to_string(i) + "]",
                                      static_cast<int>(i)));
  }
  m.Finish();
  return c;
}

std::vector<LightingPass> ParseLighting(const std::string& file, const YAML::Node& node,
                                        int fallback_line) {
  std::vector<LightingPass> passes;
  if (!node.IsDefined()) return {LightingPass{}};
  if (!node.IsSequence() || node.size() == 0) {
    FailAt(file, node, fallback_line, "lighting", "must be a non-empty list of passes");
  }
  for (size_t i = 0; i < node.size(); ++i) {
    MapReader m(node[i], file, "lighting[" + std::to_string(i) + "]", LineOf(node, fallback_line));
    LightingPass p;
    m.Get("from_s", &p.from_s, Bound::NonNegative());
    if (i == 0 && p.from_s != 0.0) m.Fail("from_s", "the first pass must start at 0");
    if (i > 0 && !(p.from_s > passes.back().from_s)) {
      m.Fail("from_s", "must be later than the previous pass's from_s");
    }
    m.GetDeg("sun_azimuth_deg", &p.lighting.sun_azimuth_rad, Bound::Closed(-360.0, 720.0));
    m.GetDeg("sun_elevation_deg", &p.lighting.sun_elevation_rad, Bound{0.0, 90.0, true, false});
    m.GetDeg("sun_angular_radius_deg", &p.lighting.sun_angular_radius_rad, Bound::Closed(0.0, 10.0));
    m.Get("sky_ambient", &p.lighting.sky_ambient);
    m.Finish();
    passes.push_back(p);
  }
  return passes;
}

}  // namespace regolith::scenarios::detail
