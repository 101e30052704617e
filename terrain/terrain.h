#pragma once
// Procedural planetary terrain: heightfield (fBm + craters), rock prototypes instanced over it,
// a continuous albedo field, and per-preset surface properties. DESIGN.md §4 terrain/.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "terrain/albedo.h"
#include "terrain/config_fields.h"
#include "terrain/far_field.h"
#include "terrain/heightfield.h"
#include "terrain/mesh.h"
#include "terrain/micro_relief.h"

namespace regolith::terrain {

enum class Preset { kLab, kEtna, kLunar, kMars };
/// "lab" | "etna" | "lunar" | "mars"; throws std::invalid_argument naming the value otherwise.
Preset ParsePreset(const std::string& name);
std::string PresetName(Preset preset);

struct CraterConfig {
  bool enabled = false;
  double sfd_c = 0.0794;          ///< N(>D) = c·D^-b per m² (lunar equilibrium c = 10^-1.1) [-]
  double sfd_b = 2.0;             ///< size-frequency slope [-]
  double min_diameter_m = 0.3;    ///< smallest crater generated [m]
  double max_diameter_m = 12.0;   ///< largest crater generated [m]
  double depth_ratio = 0.15;      ///< depth / diameter of a fresh simple crater [-]
  double rim_ratio = 0.036;       ///< rim height / diameter [-]
  double freshness_min = 1.0;     ///< each crater's relief is scaled by U(freshness_min, 1): degradation [-]
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Flag("enabled", enabled, "generate a crater population");
    v.Num("sfd_c", sfd_c, "1/m^2", Bound::Positive(), "size-frequency distribution N(>D) = c D^-b per m^2 (lunar equilibrium 10^-1.1)");
    v.Num("sfd_b", sfd_b, "-", Bound::Positive(), "size-frequency slope b");
    v.Num("min_diameter_m", min_diameter_m, "m", Bound::Positive(), "smallest crater generated");
    v.Num("max_diameter_m", max_diameter_m, "m", Bound::Positive(), "largest crater generated (> min_diameter_m)");
    v.Num("depth_ratio", depth_ratio, "-", Bound::Open(0.0, 0.5), "depth / diameter of a fresh simple crater");
    v.Num("rim_ratio", rim_ratio, "-", Bound::ClosedOpen(0.0, 0.5), "rim height / diameter (< depth_ratio)");
    v.Num("freshness_min", freshness_min, "-", Bound::OpenClosed(0.0, 1.0), "each crater's relief is scaled by U(freshness_min, 1): degradation");
  }
  bool IsValid(std::string* why) const;  ///< bounds + max > min diameter, rim below depth
};

struct RockConfig {
  bool enabled = true;
  double k = 0.05;                ///< Golombek total fractional area covered by rocks [-]
  bool lunar_q = false;           ///< q = 0.5648 + 0.01285/k (Moon) instead of 1.79 + 0.152/k (Mars)
  double min_diameter_m = 0.05;   ///< smallest rock generated [m]
  double max_diameter_m = 1.5;    ///< largest rock generated [m]
  int prototypes = 8;             ///< distinct rock shapes, instanced many times (each in two detail levels) [-]
  double burial = 0.3;            ///< fraction of rock height below ground [-]
  double flattening = 0.6;        ///< height / diameter [-]
  float albedo_mean = 0.10;       ///< mean rock albedo [0..1]
  float albedo_spread = 0.03;     ///< per-rock albedo standard deviation [-]
  int subdivisions = 3;           ///< icosphere subdivision level of a prototype (3: 1280 triangles) [-]
  double detailed_diameter_m = 0.3;  ///< rocks this large use the shape one subdivision finer [m]
  double max_tilt_rad = 0.3;      ///< largest random tilt of a placed rock [rad]
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Flag("enabled", enabled, "scatter rocks");
    v.Num("k", k, "-", Bound::Open(0.0, 1.0), "Golombek total fractional area covered by rocks");
    v.Flag("lunar_q", lunar_q, "q = 0.5648 + 0.01285/k (Moon) instead of 1.79 + 0.152/k (Mars)");
    v.Num("min_diameter_m", min_diameter_m, "m", Bound::Positive(), "smallest rock generated");
    v.Num("max_diameter_m", max_diameter_m, "m", Bound::Positive(), "largest rock generated (> min_diameter_m)");
    v.Num("prototypes", prototypes, "-", Bound::Closed(1, 1000), "distinct rock shapes, instanced many times");
    v.Num("burial", burial, "-", Bound::ClosedOpen(0.0, 1.0), "fraction of rock height below ground");
    v.Num("flattening", flattening, "-", Bound::Positive(), "height / diameter");
    v.Num("albedo_mean", albedo_mean, "-", Bound::OpenClosed(0.0, 1.0), "mean rock albedo");
    v.Num("albedo_spread", albedo_spread, "-", Bound::NonNegative(), "per-rock albedo standard deviation");
    v.Num("subdivisions", subdivisions, "-", Bound::Closed(0, 4), "icosphere subdivision level of a prototype (3: 1280 triangles)");
    v.Num("detailed_diameter_m", detailed_diameter_m, "m", Bound::Positive(), "rocks this large use the shape one subdivision finer");
    v.Angle("max_tilt_deg", max_tilt_rad, Bound::Closed(0.0, 90.0), "largest random tilt of a placed rock");
  }
  bool IsValid(std::string* why) const;  ///< bounds + max > min diameter
};

struct TerrainConfig {
  Preset preset = Preset::kEtna;
  uint64_t seed = 42;
  double size_m = 40.0;           ///< side of the square terrain, centred on the origin [m]
  double resolution_m = 0.02;     ///< heightfield spacing [m]
  double relief_m = 0.4;          ///< fBm amplitude (standard deviation of height) [m]
  double relief_wavelength_m = 12.0;  ///< wavelength of the coarsest fBm octave [m]
  double roughness = 0.5;         ///< fBm gain per octave [-]
  CraterConfig craters;
  RockConfig rocks;
  AlbedoConfig albedo;
  double sky_ambient = 0.05;      ///< sky irradiance relative to the sun's [-] (0 on the Moon)
  double wall_height_m = 0.0;     ///< height of lab walls around the area above z = 0 (0: no walls) [m]
  /// Sky radiance at the horizon / at the zenith; the mean is such that the sky still gives a
  /// horizontal surface the irradiance sky_ambient (1 = a uniform sky) [-]
  double sky_horizon_ratio = 1.0;
  FarFieldConfig far_field;       ///< the terrain ring beyond the tile, out to the horizon
  /// The preset is listed first: a scenario file's other keys override the preset's defaults.
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Enum("preset", preset, PresetNames(), "surface look whose defaults the other keys override");
    v.Num("seed", seed, "-", Bound::Any(), "terrain seed (default: the scenario seed)");
    v.Num("size_m", size_m, "m", Bound::Positive(), "side of the square terrain, centred on the origin");
    v.Num("resolution_m", resolution_m, "m", Bound::Positive(), "heightfield spacing (2 to 20000 cells per side)");
    v.Num("relief_m", relief_m, "m", Bound::NonNegative(), "fBm amplitude (standard deviation of height)");
    v.Num("relief_wavelength_m", relief_wavelength_m, "m", Bound::Positive(), "wavelength of the coarsest fBm octave");
    v.Num("roughness", roughness, "-", Bound::Open(0.0, 1.0), "fBm gain per octave");
    v.Num("sky_ambient", sky_ambient, "-", Bound::NonNegative(), "sky irradiance relative to the sun's (0 on the Moon)");
    v.Num("wall_height_m", wall_height_m, "m", Bound::NonNegative(), "height of lab walls around the area (0: no walls)");
    v.Num("sky_horizon_ratio", sky_horizon_ratio, "-", Bound::Closed(0.1, 10.0), "sky radiance at the horizon / at the zenith, at the same irradiance (1 = uniform)");
    v.Sub("craters", craters);
    v.Sub("rocks", rocks);
    v.Sub("albedo", albedo);
    v.Sub("far_field", far_field);
  }
  static const config::EnumNames<Preset>& PresetNames();
  bool IsValid(std::string* why) const;  ///< bounds + cells per side + every section's IsValid
};

/// Preset defaults (the preset's look) with size and seed applied.
TerrainConfig MakePresetConfig(Preset preset, uint64_t seed, double size_m);

struct Crater {
  Eigen::Vector2d center;  ///< world x, y [m]
  double diameter_m;
  double freshness = 1.0;  ///< relief scale in (0, 1]: 1 = fresh profile, lower = degraded [-]
};

/// kFarField: the ring beyond the tile (far_field.h), low-resolution ground out to the horizon.
enum class SurfaceId : uint8_t { kGround = 1, kRock = 2, kWall = 3, kFarField = 4 };

struct RockInstance {
  int prototype = 0;              ///< index into Terrain::rock_prototypes
  Eigen::Affine3f T_world_rock;   ///< placement incl. scale (prototype is unit diameter)
  Eigen::Vector3d center_world;   ///< base centre on the ground [m]
  double diameter_m = 0.0;
  float albedo = 0.1f;            ///< this rock's mean albedo
};

struct Terrain {
  TerrainConfig config;
  Heightfield height;
  std::vector<Crater> craters;
  std::vector<Mesh> rock_prototypes;  ///< unit-diameter meshes centred on their base (see MakeRockPrototypes)
  std::vector<RockInstance> rocks;      ///< the tile's (PlaceRocks), then the ring's (PlaceFarFieldRocks)
  Mesh walls;                          ///< static extra geometry (lab walls), world frame; may be empty
  Mesh far_field;                      ///< the ring beyond the tile (MakeFarField), world frame; may be empty
  AlbedoField albedo;
  MicroRelief micro_relief;            ///< the fBm below the grid, as a bump; empty = none
  float wall_albedo = 0.6f;

  /// Height of the heightfield (not the rocks) under world (x, y) [m].
  double GroundHeight(double x, double y) const { return height.HeightAt(x, y); }
};

/// Generates the terrain. Throws std::invalid_argument (naming the field) for invalid config.
Terrain Generate(const TerrainConfig& config);

/// The heightfield as a triangle mesh (two triangles per cell), world frame.
Mesh HeightfieldMesh(const Heightfield& height);

}  // namespace regolith::terrain
