// `regolith render`: one stereo pair of a preset terrain seen from a pose standing on it.
#include <chrono>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>

#include "sim/motion/terrain_follow.h"
#include "sim/render/renderer.h"
#include "slam/common/config_bound.h"
#include "terrain/terrain.h"
#include "tools/regolith/command.h"
#include "tools/regolith/render_io.h"

namespace {

namespace sim = regolith::sim;
namespace terrain = regolith::terrain;
constexpr double kDeg = M_PI / 180.0;

struct RenderArgs {
  std::string preset = "etna";
  uint64_t seed = 42;
  double size_m = 40.0;
  double x = 0.0, y = 0.0, yaw_deg = 0.0;
  double sun_azimuth_deg = 135.0, sun_elevation_deg = 35.0, sun_radius_deg = 0.0;
  std::string brdf = "hapke";
  int spp = 1;
  std::string shadows = "map";
  bool flat_shading = false;
  bool ideal_optics = false;
  bool no_horizon = false;
  bool flare = false;
  bool rover_shadow = false;
  std::string out;
};

int Run(const RenderArgs& a) {
  sim::Lighting lighting;
  lighting.sun_azimuth_rad = a.sun_azimuth_deg * kDeg;
  lighting.sun_elevation_rad = a.sun_elevation_deg * kDeg;
  lighting.sun_angular_radius_rad = a.sun_radius_deg * kDeg;
  if (!(a.sun_elevation_deg > 0.0)) {
    throw std::invalid_argument("--sun-elevation " + regolith::slam::config::ShortestText(a.sun_elevation_deg) +
                                ": the sun is below the horizon (must be in (0, 90] deg)");
  }
  std::string why;
  if (!lighting.IsValid(&why)) throw std::invalid_argument("lighting." + why);
  if (a.shadows != "map" && a.shadows != "rays")
    throw std::invalid_argument("--shadows must be map or rays, got '" + a.shadows + "'");
  sim::RenderConfig config;
  config.brdf = sim::ParseBrdf(a.brdf);
  config.samples_per_pixel = a.spp;
  config.seed = a.seed;
  config.smooth_shading = !a.flat_shading;
  if (a.ideal_optics) {  // the sensor before issue 14: no lens PSF, no vignetting
    config.sensor.mtf50_cycles_px = 0.0;
    config.sensor.vignetting = 0.0;
  }
  config.flare.enabled = a.flare;  // glare, ghosts, the sun's disc and bloom near the sun (flare.h)
  config.rover.shadow = a.rover_shadow;  // the rover's body on the default path footprint (rover_body.h)
  config.shadows = a.shadows == "map" ? sim::ShadowMode::kSunMap : sim::ShadowMode::kRays;
  if (!config.IsValid(&why)) throw std::invalid_argument(why);
  terrain::TerrainConfig tc = terrain::MakePresetConfig(terrain::ParsePreset(a.preset), a.seed, a.size_m);
  if (a.no_horizon) {  // the world before issue 14's horizon: the tile ends in view, a uniform sky
    tc.far_field.enabled = false;
    tc.sky_horizon_ratio = 1.0;
  }
  if (!tc.IsValid(&why)) throw std::invalid_argument(why);
  // Written as !(... <= ...) so that NaN fails too (every comparison with NaN is false).
  if (!std::isfinite(a.yaw_deg)) throw std::invalid_argument("--yaw must be finite, got " + std::to_string(a.yaw_deg));
  if (!(std::abs(a.x) <= 0.5 * a.size_m) || !(std::abs(a.y) <= 0.5 * a.size_m))
    throw std::invalid_argument("--x/--y (" + std::to_string(a.x) + ", " + std::to_string(a.y) +
                                ") lies outside the " + std::to_string(a.size_m) + " m terrain");
  regolith::tools::PrepareWritableFolder(a.out);
  const auto t0 = std::chrono::steady_clock::now();
  const terrain::Terrain t = terrain::Generate(tc);
  const sim::StereoRigConfig rig;
  const sim::StereoRenderer renderer(t, rig, config, rig.Geometry(), sim::motion::WheelContactsBody(sim::PathConfig{}));
  const auto t1 = std::chrono::steady_clock::now();
  const sim::StereoPair pair =
      renderer.Render(regolith::tools::BodyOnGround(t, a.x, a.y, a.yaw_deg * kDeg), lighting, 0);
  const auto t2 = std::chrono::steady_clock::now();
  regolith::tools::WriteStereoPair(a.out, pair, rig);
  const auto secs = [](auto d) { return std::chrono::duration<double>(d).count(); };
  std::cout << "render " << a.preset << " seed " << a.seed << " at (" << a.x << ", " << a.y << ") yaw " << a.yaw_deg
            << " deg, sun az " << a.sun_azimuth_deg << " el " << a.sun_elevation_deg << ", brdf " << a.brdf
            << ", spp " << a.spp << ": terrain + BVH " << secs(t1 - t0) << " s, pair " << secs(t2 - t1) << " s\n"
            << "wrote " << a.out << "/{left.png, right.png, depth.exr, semantic.png, camera.yaml, preview.png}\n";
  return 0;
}

const regolith::tools::CommandRegistrar kRender{
    "render", "Render one stereo pair (+ depth, semantic, camera.yaml) of a preset terrain", [](CLI::App& sub) {
      auto a = std::make_shared<RenderArgs>();
      sub.add_option("--preset", a->preset, "lab | etna | lunar | mars")->capture_default_str();
      sub.add_option("--seed", a->seed, "terrain and sensor-noise seed")->capture_default_str()->check(regolith::tools::SeedValue());
      sub.add_option("--size", a->size_m, "terrain side [m]")->capture_default_str();
      sub.add_option("--x", a->x, "body position east [m]")->capture_default_str();
      sub.add_option("--y", a->y, "body position north [m]")->capture_default_str();
      sub.add_option("--yaw", a->yaw_deg, "heading, counter-clockwise from east [deg]")->capture_default_str();
      sub.add_option("--sun-azimuth", a->sun_azimuth_deg, "clockwise from north [deg]")->capture_default_str();
      sub.add_option("--sun-elevation", a->sun_elevation_deg, "above the horizon, > 0 [deg]")->capture_default_str();
      sub.add_option("--sun-radius", a->sun_radius_deg, "angular radius for soft shadows, 0 = hard [deg]")
          ->capture_default_str();
      sub.add_option("--brdf", a->brdf, "lambert | oren_nayar | lommel_seeliger | hapke")->capture_default_str();
      sub.add_option("--spp", a->spp, "samples per pixel (1, 4, 9, ...)")->capture_default_str()->check(regolith::tools::IntegerIn(1, 4096));
      sub.add_option("--shadows", a->shadows, "map (sun-visibility map) | rays (a shadow ray per sample)")
          ->capture_default_str();
      sub.add_flag("--flat-shading", a->flat_shading, "facet normals, no micro-relief, full albedo detail (the look before issue 12)");
      sub.add_flag("--ideal-optics", a->ideal_optics, "no lens PSF, no vignetting (the sensor before issue 14)");
      sub.add_flag("--no-horizon", a->no_horizon, "no far-field ring, a uniform sky (the world before issue 14's horizon)");
      sub.add_flag("--flare", a->flare, "lens flare, veiling glare, the sun's disc and bloom when the sun is near the view");
      sub.add_flag("--rover-shadow", a->rover_shadow, "the rover's body, wheels and mast cast their shadow (a low sun behind puts it in view)");
      sub.add_option("--out", a->out, "output folder")->required();
      return [a] { return Run(*a); };
    }};

}  // namespace
