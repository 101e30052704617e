// `regolith bench render`: stereo pairs per second of the renderer (shading, sensor, ground truth)
// against bare Embree casting the same primary + shadow rays in the same run on the same scene.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "sim/render/ray_scene.h"
#include "sim/render/renderer.h"
#include "terrain/terrain.h"
#include "tools/regolith/bench.h"
#include "tools/regolith/render_io.h"

namespace {

namespace sim = regolith::sim;
namespace terrain = regolith::terrain;
using Clock = std::chrono::steady_clock;

struct BenchArgs {
  std::string preset = "etna";
  uint64_t seed = 42;
  int frames = 30;
  double size_m = 40.0;
  int spp = 1;
};

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// Body poses along a straight drive through the middle of the terrain.
std::vector<Eigen::Isometry3d> Drive(const terrain::Terrain& t, int frames) {
  std::vector<Eigen::Isometry3d> poses;
  const double half = 0.2 * t.config.size_m;
  for (int i = 0; i < frames; ++i) {
    const double s = frames > 1 ? -half + 2 * half * i / (frames - 1) : 0.0;
    poses.push_back(regolith::tools::BodyOnGround(t, s, 0.3 * s, 0.3 + 0.05 * i));
  }
  return poses;
}

/// Seconds per stereo pair of the renderer with the given shadow mode (sun map built beforehand).
double TimeRenderer(const terrain::Terrain& t, const BenchArgs& a, sim::ShadowMode mode, const sim::Lighting& sun,
                    const std::vector<Eigen::Isometry3d>& poses, double* map_seconds) {
  sim::RenderConfig config;
  config.samples_per_pixel = a.spp;
  config.shadows = mode;
  const sim::StereoRenderer renderer(t, sim::StereoRigConfig{}, config);
  const auto m0 = Clock::now();
  renderer.PrepareLighting(sun);
  if (map_seconds) *map_seconds = Seconds(m0, Clock::now());
  renderer.Render(poses[0], sun, 0);  // warm-up
  const auto t0 = Clock::now();
  for (size_t i = 0; i < poses.size(); ++i) renderer.Render(poses[i], sun, static_cast<int64_t>(i));
  return Seconds(t0, Clock::now()) / poses.size();
}

double TimeBare(const sim::RayScene& scene, const sim::StereoRigConfig& rig, const sim::Lighting& sun,
                const std::vector<Eigen::Isometry3d>& poses, int64_t* lit) {
  const sim::PinholeCamera cam = rig.Camera();
  const Eigen::Vector3f l = sun.SunDirectionWorld().cast<float>();
  const Eigen::Isometry3d T_body_left = rig.T_body_left(), T_left_right = rig.T_right_left().inverse();
  scene.CastBare(poses[0] * T_body_left, cam, l);  // warm-up
  const auto t0 = Clock::now();
  for (const Eigen::Isometry3d& T_world_body : poses) {
    const Eigen::Isometry3d T_world_left = T_world_body * T_body_left;
    *lit += scene.CastBare(T_world_left, cam, l) + scene.CastBare(T_world_left * T_left_right, cam, l);
  }
  return Seconds(t0, Clock::now()) / poses.size();
}

int Run(const BenchArgs& a) {
  if (a.frames < 1) throw std::invalid_argument("--frames must be >= 1, got " + std::to_string(a.frames));
  const auto g0 = Clock::now();
  const terrain::Terrain t = terrain::Generate(terrain::MakePresetConfig(terrain::ParsePreset(a.preset), a.seed, a.size_m));
  const auto g1 = Clock::now();
  sim::Lighting sun;  // defaults: azimuth 135°, elevation 35°
  const std::vector<Eigen::Isometry3d> poses = Drive(t, a.frames);
  const sim::StereoRigConfig rig;
  const auto b0 = Clock::now();
  const sim::RayScene scene(t);
  const double bvh_s = Seconds(b0, Clock::now());
  int64_t lit = 0;
  const double bare_s = TimeBare(scene, rig, sun, poses, &lit);
  double map_s = 0.0;
  const double map_mode_s = TimeRenderer(t, a, sim::ShadowMode::kSunMap, sun, poses, &map_s);
  const double ray_mode_s = TimeRenderer(t, a, sim::ShadowMode::kRays, sun, poses, nullptr);
  const double rays_per_pair = 2.0 * rig.width * rig.height * 2.0;  // primary + shadow, both cameras (bound)
  std::cout << "preset: " << a.preset << "\nframes: " << a.frames << "\nimage: " << rig.width << "x" << rig.height
            << "\nspp: " << a.spp << "\nground_triangles: " << scene.ground_triangles()
            << "\nrock_instances: " << scene.rock_instances() << "\nterrain_generate_s: " << Seconds(g0, g1)
            << "\nbvh_build_s: " << bvh_s << "\nsun_map_build_s: " << map_s
            << "\nbare_embree_pairs_per_s: " << 1.0 / bare_s
            << "\nbare_embree_mrays_per_s: " << rays_per_pair / bare_s * 1e-6 * (lit > 0 ? 1.0 : 1.0)
            << "\nstereo_pairs_per_s: " << 1.0 / map_mode_s
            << "\nratio_vs_bare_embree: " << bare_s / map_mode_s
            << "\nstereo_pairs_per_s_incl_sun_map_once: " << a.frames / (map_mode_s * a.frames + map_s)
            << "\nexact_shadow_rays_pairs_per_s: " << 1.0 / ray_mode_s
            << "\nexact_shadow_rays_ratio_vs_bare_embree: " << bare_s / ray_mode_s
            << "\nlit_fraction_bare: " << lit / (2.0 * a.frames * rig.width * rig.height) << "\n";
  return 0;
}

const regolith::tools::BenchRegistrar kRenderBench{
    "render", "Stereo pairs/s of the renderer vs bare Embree primary + shadow rays (same run, same scene)",
    [](CLI::App& sub) {
      auto a = std::make_shared<BenchArgs>();
      sub.add_option("--preset", a->preset, "lab | etna | lunar | mars")->capture_default_str();
      sub.add_option("--seed", a->seed, "terrain seed")->capture_default_str();
      sub.add_option("--frames", a->frames, "stereo pairs per timed run")->capture_default_str();
      sub.add_option("--size", a->size_m, "terrain side [m]")->capture_default_str();
      sub.add_option("--spp", a->spp, "samples per pixel")->capture_default_str();
      return [a] { return Run(*a); };
    }};

}  // namespace
