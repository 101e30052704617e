// Preset looks (DESIGN.md §4 terrain/). Albedo values: basalt ~0.1 (Etna lava fields), lunar
// regolith ~0.2 in the visible (mare 0.07–0.1, highland 0.25–0.3), Martian soil ~0.2–0.25.
#include <stdexcept>

#include "terrain/terrain.h"

namespace regolith::terrain {

Preset ParsePreset(const std::string& name) {
  if (name == "lab") return Preset::kLab;
  if (name == "etna") return Preset::kEtna;
  if (name == "lunar") return Preset::kLunar;
  if (name == "mars") return Preset::kMars;
  throw std::invalid_argument("terrain.preset: unknown value '" + name +
                              "' (allowed: lab, etna, lunar, mars)");
}

std::string PresetName(Preset preset) {
  switch (preset) {
    case Preset::kLab: return "lab";
    case Preset::kEtna: return "etna";
    case Preset::kLunar: return "lunar";
    case Preset::kMars: return "mars";
  }
  return "unknown";
}

namespace {

// DLR's planetary exploration lab: a flat sand/gravel floor, walls, large rock replicas.
void ApplyLab(TerrainConfig* c) {
  c->relief_m = 0.01;
  c->relief_wavelength_m = 2.0;
  c->rocks.k = 0.06;
  c->rocks.min_diameter_m = 0.15;
  c->rocks.max_diameter_m = 1.0;
  c->rocks.burial = 0.15;
  c->rocks.albedo_mean = 0.22f;
  c->rocks.albedo_spread = 0.05f;
  c->albedo.mean = 0.3;
  c->albedo.large_contrast = 0.15;
  c->sky_ambient = 0.3;
  c->wall_height_m = 3.0;
}

// Etna lava field: dark basalt, small scoria/lapilli rocks, low relief, repetitive appearance.
void ApplyEtna(TerrainConfig* c) {
  c->relief_m = 0.25;
  c->relief_wavelength_m = 10.0;
  c->rocks.k = 0.08;
  c->rocks.min_diameter_m = 0.05;
  c->rocks.max_diameter_m = 0.8;
  c->rocks.albedo_mean = 0.08f;
  c->rocks.albedo_spread = 0.02f;
  c->albedo.mean = 0.1;
  c->albedo.large_contrast = 0.3;
  c->sky_ambient = 0.08;
  c->sky_horizon_ratio = 2.5;  // a clear sky brightens towards the horizon
  c->far_field.enabled = true;
  c->far_field.hill_relief_m = 6.0;  // the flanks of the volcano and its cones
  c->far_field.planet_radius_m = 6.371e6;
}

// Lunar mare/highland mix: an equilibrium crater population, bright regolith, no sky light.
void ApplyLunar(TerrainConfig* c) {
  c->relief_m = 0.15;
  c->relief_wavelength_m = 16.0;
  c->craters.enabled = true;
  c->craters.min_diameter_m = 0.3;
  c->craters.max_diameter_m = 15.0;
  c->craters.freshness_min = 0.3;  // equilibrium: most small craters are degraded
  c->rocks.k = 0.01;
  c->rocks.lunar_q = true;
  c->rocks.min_diameter_m = 0.05;
  c->rocks.max_diameter_m = 1.5;
  c->rocks.albedo_mean = 0.26f;
  c->rocks.albedo_spread = 0.05f;
  c->albedo.mean = 0.22;
  c->albedo.large_contrast = 0.2;
  c->sky_ambient = 0.0;  // black sky: sky_horizon_ratio has nothing to shape
  c->far_field.enabled = true;
  c->far_field.hill_relief_m = 5.0;
  c->far_field.hill_wavelength_m = 600.0;
  c->far_field.planet_radius_m = 1.7374e6;  // the horizon of a rover camera is 2-3 km away
}

// Mars (Viking/Pathfinder-like): a Golombek rock field on reddish, medium-albedo soil.
void ApplyMars(TerrainConfig* c) {
  c->relief_m = 0.3;
  c->relief_wavelength_m = 14.0;
  c->rocks.k = 0.1;
  c->rocks.min_diameter_m = 0.05;
  c->rocks.max_diameter_m = 2.0;
  c->rocks.albedo_mean = 0.17f;
  c->rocks.albedo_spread = 0.04f;
  c->albedo.mean = 0.22;
  c->albedo.large_contrast = 0.25;
  c->sky_ambient = 0.15;
  c->sky_horizon_ratio = 1.5;  // dust: a hazy sky, brighter low down
  c->far_field.enabled = true;
  c->far_field.hill_relief_m = 4.0;
  c->far_field.planet_radius_m = 3.3895e6;
}

}  // namespace

TerrainConfig MakePresetConfig(Preset preset, uint64_t seed, double size_m) {
  TerrainConfig c;
  c.preset = preset;
  c.seed = seed;
  c.size_m = size_m;
  switch (preset) {
    case Preset::kLab: ApplyLab(&c); break;
    case Preset::kEtna: ApplyEtna(&c); break;
    case Preset::kLunar: ApplyLunar(&c); break;
    case Preset::kMars: ApplyMars(&c); break;
  }
  return c;
}

}  // namespace regolith::terrain
