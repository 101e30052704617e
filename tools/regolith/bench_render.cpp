// `regolith bench render`: stereo pairs per second of the renderer (shading, sensor, ground truth)
// against bare Embree casting the same primary + shadow rays in the same run on the same scene.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "sim/motion/terrain_follow.h"
#include "sim/render/motion_blur.h"
#include "sim/render/ray_scene.h"
#include "sim/render/render_view.h"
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

/// The wheels' tracks along the drive, extended 10 m beyond both ends, stamped at t = -1 s.
std::shared_ptr<const sim::WheelTracks> DriveTracks(const std::vector<Eigen::Isometry3d>& poses, double wheel_width_m) {
  std::vector<std::vector<sim::TrackSample>> wheels;
  for (const Eigen::Vector3d& c : regolith::sim::motion::WheelContactsBody(regolith::sim::PathConfig{})) {
    std::vector<sim::TrackSample>& samples = wheels.emplace_back();
    for (size_t i = 0; i + 1 < poses.size(); ++i) {
      Eigen::Vector2f a = (poses[i] * c).head<2>().cast<float>(), b = (poses[i + 1] * c).head<2>().cast<float>();
      const Eigen::Vector2f dir = (b - a).normalized();
      if (i == 0) a -= 10.0f * dir;
      if (i + 2 == poses.size()) b += 10.0f * dir;
      for (int k = 0; k < 100; ++k) samples.push_back({a + (b - a) * (k / 100.0f), -1.0f});  // as 20 ms samples
    }
  }
  return sim::TracksOfWheels(wheels, static_cast<float>(wheel_width_m));
}

sim::RenderConfig Config(const BenchArgs& a, sim::ShadowMode mode, bool smooth = true) {
  sim::RenderConfig config;
  config.smooth_shading = smooth;
  config.samples_per_pixel = a.spp;
  config.shadows = mode;
  config.seed = a.seed;
  return config;
}

/// Bare Embree for one stereo pair: the same primary rays and one shadow ray per hit.
int64_t CastBarePair(const sim::RayScene& scene, const sim::StereoRigConfig& rig, const Eigen::Vector3f& l,
                     const Eigen::Isometry3d& T_world_body) {
  const Eigen::Isometry3d T_world_left = T_world_body * rig.T_body_left();
  return scene.CastBare(T_world_left, rig.Camera(), l) +
         scene.CastBare(T_world_left * rig.T_right_left().inverse(), rig.Camera(), l);
}

struct Timing {
  double bare_s = 0.0;                ///< bare Embree, summed wall time over the frames
  std::vector<double> renderer_s;     ///< per renderer, in the order given
};

/// Frames interleave bare Embree and every renderer, so load from other processes hits all alike.
Timing TimeInterleaved(const sim::RayScene& scene, const std::vector<const sim::StereoRenderer*>& renderers,
                       const sim::Lighting& sun, const std::vector<Eigen::Isometry3d>& poses, int64_t* lit) {
  const sim::StereoRigConfig& rig = renderers.front()->rig();
  const Eigen::Vector3f l = sun.SunDirectionWorld().cast<float>();
  CastBarePair(scene, rig, l, poses[0]);  // warm-up of every path
  for (const sim::StereoRenderer* r : renderers) r->Render(poses[0], sun, 0);
  Timing t;
  t.renderer_s.assign(renderers.size(), 0.0);
  for (size_t i = 0; i < poses.size(); ++i) {
    auto t0 = Clock::now();
    *lit += CastBarePair(scene, rig, l, poses[i]);
    t.bare_s += Seconds(t0, Clock::now());
    for (size_t k = 0; k < renderers.size(); ++k) {
      t0 = Clock::now();
      renderers[k]->Render(poses[i], sun, static_cast<int64_t>(i));
      t.renderer_s[k] += Seconds(t0, Clock::now());
    }
  }
  return t;
}

/// Single-thread cost of one albedo evaluation, the main per-hit shading cost outside Embree.
double AlbedoNsPerCall(const terrain::Terrain& t) {
  constexpr int kCalls = 1 << 20;
  float sink = 0.0f;
  const auto t0 = Clock::now();
  for (int i = 0; i < kCalls; ++i)
    sink += t.albedo.At(Eigen::Vector3f(0.00137f * (i & 4095), 0.0021f * (i >> 12), 0.0f));
  const double ns = Seconds(t0, Clock::now()) * 1e9 / kCalls;
  return sink > -1.0f ? ns : -ns;  // keep the loop alive
}

/// Time of the float motion blur ÷ that of the double-precision reference it replaced, on one
/// rendered view and a rover-like motion over a 5 ms exposure (0.3 rad/s yaw, 0.2 m/s), both run
/// alternately `rounds` times in this process; with a distorted camera the blur gets the ray table.
double MotionBlurTimeRatio(const sim::StereoRenderer& renderer, const Eigen::Isometry3d& T_world_body, bool distorted) {
  sim::PinholeCamera cam = renderer.rig().Camera();
  if (distorted) {
    cam.k1 = -0.08;
    cam.k2 = 0.01;
  }
  const sim::RenderedView view =
      renderer.TraceRadiance(T_world_body * renderer.rig().T_body_left(), sim::Lighting{}, 0);
  std::vector<Eigen::Isometry3d> motion;
  for (int k = 0; k < 5; ++k) {
    const double t = 0.005 * (k / 4.0 - 0.5);
    Eigen::Isometry3d T(Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d::UnitY()));
    T.translation() = Eigen::Vector3d(0.0, 0.0, 0.2 * t);
    motion.push_back(T);
  }
  const sim::DistortedRayTable rays =
      distorted ? sim::BuildDistortedRays(cam, sim::SubPixelOffsets(1)) : sim::DistortedRayTable{};
  const std::vector<Eigen::Vector2f>* table = distorted ? &rays.xy_per_sample[0] : nullptr;
  double fast_s = 0.0, ref_s = 0.0;
  for (int round = 0; round < 3; ++round) {
    auto t0 = Clock::now();
    sim::MotionBlur(view.image, view.depth, cam, motion, 24, nullptr, table);
    fast_s += Seconds(t0, Clock::now());
    t0 = Clock::now();
    sim::MotionBlurReference(view.image, view.depth, cam, motion, 24);
    ref_s += Seconds(t0, Clock::now());
  }
  return fast_s / ref_s;
}

int Run(const BenchArgs& a) {
  if (a.frames < 1) throw std::invalid_argument("--frames must be >= 1, got " + std::to_string(a.frames));
  const auto g0 = Clock::now();
  const terrain::Terrain t = terrain::Generate(terrain::MakePresetConfig(terrain::ParsePreset(a.preset), a.seed, a.size_m));
  const auto g1 = Clock::now();
  const sim::Lighting sun;  // defaults: azimuth 135°, elevation 35°
  const std::vector<Eigen::Isometry3d> poses = Drive(t, a.frames);
  const sim::StereoRigConfig rig;
  const auto b0 = Clock::now();
  const sim::RayScene scene(t);
  const double bvh_s = Seconds(b0, Clock::now());
  const sim::StereoRenderer map_renderer(t, rig, Config(a, sim::ShadowMode::kSunMap));
  const sim::StereoRenderer ray_renderer(t, rig, Config(a, sim::ShadowMode::kRays));
  const sim::StereoRenderer flat_renderer(t, rig, Config(a, sim::ShadowMode::kSunMap, false));
  // The scene before the far field (issue 14): the tile ends in view. And the ring without its rocks.
  terrain::TerrainConfig no_ring_config = t.config, no_ring_rocks_config = t.config;
  no_ring_config.far_field.enabled = false;
  no_ring_rocks_config.far_field.rock_band_m = 0.0;
  const terrain::Terrain no_ring = terrain::Generate(no_ring_config);
  const terrain::Terrain no_ring_rocks = terrain::Generate(no_ring_rocks_config);
  const sim::StereoRenderer no_ring_renderer(no_ring, rig, Config(a, sim::ShadowMode::kSunMap));
  const sim::StereoRenderer no_ring_rocks_renderer(no_ring_rocks, rig, Config(a, sim::ShadowMode::kSunMap));
  sim::RenderConfig rover_config = Config(a, sim::ShadowMode::kSunMap);
  rover_config.rover.shadow = true;
  const sim::StereoRenderer rover_renderer(t, rig, rover_config, rig.Geometry(),
                                           regolith::sim::motion::WheelContactsBody(regolith::sim::PathConfig{}));
  // Wheel tracks in view on every frame (the worst case): the four wheels' contacts along the
  // drive's own line, stamped before the first frame, so the cameras look along the ruts.
  sim::RenderConfig tracks_config = Config(a, sim::ShadowMode::kSunMap);
  tracks_config.rover.tracks = true;
  const sim::StereoRenderer tracks_renderer(t, rig, tracks_config, rig.Geometry(),
                                            regolith::sim::motion::WheelContactsBody(regolith::sim::PathConfig{}),
                                            DriveTracks(poses, tracks_config.rover.wheel_width_m));
  const auto m0 = Clock::now();
  map_renderer.PrepareLighting(sun);
  const double sun_map_s = Seconds(m0, Clock::now());
  int64_t lit = 0;
  const Timing tm = TimeInterleaved(
      scene, {&map_renderer, &ray_renderer, &flat_renderer, &no_ring_renderer, &no_ring_rocks_renderer}, sun, poses, &lit);
  const double map_s = tm.renderer_s[0], rays_s = tm.renderer_s[1], flat_s = tm.renderer_s[2],
               no_ring_s = tm.renderer_s[3], no_ring_rocks_s = tm.renderer_s[4];
  // The rover's shadow costs only where it is in view: a sun low behind the drive (headings
  // 73° to 350° clockwise from north), timed against the same renderer without the rover.
  sim::Lighting behind;
  behind.sun_azimuth_rad = 215.0 * M_PI / 180.0;
  behind.sun_elevation_rad = 25.0 * M_PI / 180.0;
  int64_t lit_behind = 0;
  const Timing tb =
      TimeInterleaved(scene, {&map_renderer, &rover_renderer, &tracks_renderer}, behind, poses, &lit_behind);
  const double n = a.frames, pixels = 2.0 * rig.width * rig.height * n;
  std::cout << "preset: " << a.preset << "\nframes: " << a.frames << "\nimage: " << rig.width << "x" << rig.height
            << "\nspp: " << a.spp << "\nground_triangles: " << scene.ground_triangles()
            << "\nrock_instances: " << scene.rock_instances() << "\nterrain_generate_s: " << Seconds(g0, g1)
            << "\nbvh_build_s: " << bvh_s << "\nsun_map_build_s: " << sun_map_s
            << "\nbare_embree_pairs_per_s: " << n / tm.bare_s
            << "\nbare_embree_mrays_per_s: " << (pixels + lit) / tm.bare_s * 1e-6
            << "\nstereo_pairs_per_s: " << n / map_s
            << "\nratio_vs_bare_embree: " << tm.bare_s / map_s
            << "\nstereo_pairs_per_s_incl_one_sun_map: " << n / (map_s + sun_map_s)
            << "\nflat_shading_pairs_per_s: " << n / flat_s
            << "\nflat_shading_ratio_vs_bare_embree: " << tm.bare_s / flat_s
            << "\nsmooth_vs_flat_shading_time_ratio: " << map_s / flat_s
            << "\nexact_shadow_rays_pairs_per_s: " << n / rays_s
            << "\nexact_shadow_rays_ratio_vs_bare_embree: " << tm.bare_s / rays_s
            << "\nfar_field_triangles: " << t.far_field.triangles.size()
            << "\nno_far_field_pairs_per_s: " << n / no_ring_s
            << "\nfar_field_vs_none_time_ratio: " << map_s / no_ring_s
            << "\nfar_field_rock_instances: " << t.rocks.size() - no_ring_rocks.rocks.size()
            << "\nfar_field_rocks_vs_no_ring_rocks_time_ratio: " << map_s / no_ring_rocks_s
            << "\nrover_shadow_ratio_vs_bare_embree: " << tb.bare_s / tb.renderer_s[1]
            << "\nrover_shadow_vs_none_time_ratio: " << tb.renderer_s[1] / tb.renderer_s[0]
            << "\nwheel_tracks_vs_none_time_ratio: " << tb.renderer_s[2] / tb.renderer_s[0]
            << "\nmotion_blur_vs_reference_time_ratio: " << MotionBlurTimeRatio(map_renderer, poses[0], false)
            << "\nmotion_blur_distorted_vs_reference_time_ratio: " << MotionBlurTimeRatio(map_renderer, poses[0], true)
            << "\nlit_fraction: " << lit / pixels << "\nalbedo_ns_per_call_1_thread: " << AlbedoNsPerCall(t) << "\n";
  return 0;
}

const regolith::tools::BenchRegistrar kRenderBench{
    "render", "Stereo pairs/s of the renderer vs bare Embree primary + shadow rays (same run, same scene)",
    [](CLI::App& sub) {
      auto a = std::make_shared<BenchArgs>();
      sub.add_option("--preset", a->preset, "lab | etna | lunar | mars")->capture_default_str();
      sub.add_option("--seed", a->seed, "terrain seed")->capture_default_str()->check(regolith::tools::SeedValue());
      sub.add_option("--frames", a->frames, "stereo pairs per timed run")->capture_default_str();
      sub.add_option("--size", a->size_m, "terrain side [m]")->capture_default_str();
      sub.add_option("--spp", a->spp, "samples per pixel")->capture_default_str();
      return [a] { return Run(*a); };
    }};

}  // namespace
