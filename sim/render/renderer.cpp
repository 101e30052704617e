#include "sim/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "sim/render/hash_random.h"
#include "sim/render/motion_blur.h"
#include "sim/render/ray_scene.h"
#include "sim/render/render_view.h"
#include "sim/render/sensor.h"
#include "sim/render/stage_clock.h"
#include "sim/render/sun_map.h"

namespace regolith::sim {

struct StereoRenderer::State {
  State(const RenderConfig& config, const PinholeCamera& camera)
      : reflectance(config.brdf, config.brdf_params), sensor(config.sensor, camera) {}
  PinholeCamera camera[2];  // left, right
  Reflectance reflectance;
  SensorModel sensor;
  std::vector<Eigen::Vector2f> offsets;
  DistortedRayTable distorted[2];
  BoundingSphere rover_sphere_body;  // of the rover body, when the scene has one
  mutable std::mutex sun_mutex;
  // The last few sun maps, most recent first: scenarios alternate between a few lightings.
  static constexpr size_t kSunMapCache = 4;
  mutable std::vector<std::pair<Eigen::Vector4d, std::shared_ptr<const SunVisibilityMap>>> sun_maps;
};

StereoRenderer::StereoRenderer(const terrain::Terrain& terrain, StereoRigConfig rig, RenderConfig config)
    : StereoRenderer(terrain, rig, config, rig.Geometry()) {}

StereoRenderer::StereoRenderer(const terrain::Terrain& terrain, StereoRigConfig rig, RenderConfig config,
                               RigGeometry geometry)
    : terrain_(terrain), rig_(rig), geometry_(geometry), config_(config) {
  if (config_.rover.shadow || config_.rover.tracks)
    throw std::invalid_argument(std::string("render.rover.") + (config_.rover.shadow ? "shadow" : "tracks") +
                                ": true needs the rover's wheel contacts (a scenario's path footprint)");
  Init(terrain::Mesh{});
}

StereoRenderer::StereoRenderer(const terrain::Terrain& terrain, StereoRigConfig rig, RenderConfig config,
                               RigGeometry geometry, const std::array<Eigen::Vector3d, 4>& wheel_contacts_body,
                               std::shared_ptr<const WheelTracks> tracks)
    : terrain_(terrain), rig_(rig), geometry_(geometry), config_(config), tracks_(std::move(tracks)) {
  if (config_.rover.tracks && !tracks_)
    throw std::invalid_argument("render.rover.tracks: true needs the drive's wheel tracks (a scenario's trajectory)");
  if (!config_.rover.tracks) tracks_.reset();
  terrain::Mesh body;
  if (config_.rover.shadow) {
    const RoverMount mount{wheel_contacts_body, geometry_.T_body_left.translation(), geometry_.T_body_right.translation()};
    body = BuildRoverMesh(config_.rover, mount);
  }
  Init(body);
}

void StereoRenderer::Init(const terrain::Mesh& rover_body) {
  std::string why;
  if (!rig_.IsValid(&why)) throw std::invalid_argument("rig." + why);
  if (!config_.IsValid(&why)) throw std::invalid_argument("render." + why);
  scene_ = std::make_unique<RayScene>(terrain_, rover_body);
  state_ = std::make_unique<State>(config_, geometry_.left);
  state_->rover_sphere_body = BoundingSphereOf(rover_body);
  state_->camera[0] = geometry_.left;
  state_->camera[1] = geometry_.right;
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(config_.samples_per_pixel))));
  state_->offsets = SubPixelOffsets(side);
  for (int c = 0; c < 2; ++c) {
    if (state_->camera[c].HasDistortion()) state_->distorted[c] = BuildDistortedRays(state_->camera[c], state_->offsets);
  }
}

StereoRenderer::~StereoRenderer() = default;

namespace {

/// The cached sun map for this lighting, built (outside the lock) when missing.
std::shared_ptr<const SunVisibilityMap> SunMapFor(const RayScene& scene, const terrain::Terrain& terrain,
                                                  const Lighting& lighting, int samples, std::mutex* mutex,
                                                  std::vector<std::pair<Eigen::Vector4d, std::shared_ptr<const SunVisibilityMap>>>* cache,
                                                  size_t capacity) {
  const Eigen::Vector4d key(lighting.sun_azimuth_rad, lighting.sun_elevation_rad, lighting.sun_angular_radius_rad,
                            samples);
  {
    std::lock_guard<std::mutex> lock(*mutex);
    for (size_t i = 0; i < cache->size(); ++i) {
      if ((*cache)[i].first != key) continue;
      std::rotate(cache->begin(), cache->begin() + i, cache->begin() + i + 1);  // most recent first
      return cache->front().second;
    }
  }
  auto map = std::make_shared<const SunVisibilityMap>(scene, terrain.height, lighting.SunDirectionWorld().cast<float>(),
                                                      static_cast<float>(lighting.sun_angular_radius_rad), samples,
                                                      &terrain.far_field);
  std::lock_guard<std::mutex> lock(*mutex);
  cache->insert(cache->begin(), {key, map});
  if (cache->size() > capacity) cache->pop_back();
  return map;
}

}  // namespace

void StereoRenderer::PrepareLighting(const Lighting& lighting) const {
  std::string why;
  if (!lighting.IsValid(&why)) throw std::invalid_argument("lighting." + why);
  if (config_.shadows != ShadowMode::kSunMap) return;
  SunMapFor(*scene_, terrain_, lighting, config_.soft_shadow_samples, &state_->sun_mutex, &state_->sun_maps,
            State::kSunMapCache);
}

namespace {

uint64_t SensorKey(uint64_t seed, uint64_t stream) { return HashCombine(HashCombine(seed, StreamId("sensor")), stream); }

/// Everything TraceView needs for one view; holds the sun map alive while the view renders.
struct ShadingHandle {
  ViewShading shading;
  std::shared_ptr<const SunVisibilityMap> sun_map;
};

}  // namespace

RenderedView StereoRenderer::TraceRadiance(const Eigen::Isometry3d& T_world_cam, const Lighting& lighting,
                                           uint64_t noise_stream) const {
  return TraceCamera(0, T_world_cam, lighting, noise_stream);
}

RenderedView StereoRenderer::TraceCamera(int cam, const Eigen::Isometry3d& T_world_cam, const Lighting& lighting,
                                         uint64_t noise_stream, double time_s) const {
  std::string why;
  if (!lighting.IsValid(&why)) throw std::invalid_argument("lighting." + why);
  ShadingHandle h;
  ViewShading& sh = h.shading;
  sh.scene = scene_.get();
  sh.terrain = &terrain_;
  sh.reflectance = &state_->reflectance;
  if (config_.shadows == ShadowMode::kSunMap)
    h.sun_map = SunMapFor(*scene_, terrain_, lighting, config_.soft_shadow_samples, &state_->sun_mutex,
                          &state_->sun_maps, State::kSunMapCache);
  sh.sun_map = h.sun_map.get();
  sh.distorted = state_->camera[cam].HasDistortion() ? &state_->distorted[cam] : nullptr;
  sh.offsets = state_->offsets;
  sh.shading_samples = config_.samples_per_pixel;
  sh.sun_dir = lighting.SunDirectionWorld().cast<float>();
  sh.sun_radius_rad = static_cast<float>(lighting.sun_angular_radius_rad);
  sh.sky_ambient = static_cast<float>(lighting.sky_ambient >= 0.0 ? lighting.sky_ambient : terrain_.config.sky_ambient);
  sh.sky_horizon_ratio = static_cast<float>(terrain_.config.sky_horizon_ratio);
  sh.jitter_key = HashCombine(HashCombine(config_.seed, StreamId("sun_jitter")), noise_stream);
  sh.smooth_shading = config_.smooth_shading;
  RoverPose rover;
  if (scene_->has_rover()) {  // the body the camera is mounted on, at the camera's own time
    const Eigen::Isometry3d& T_body_cam = cam == 0 ? geometry_.T_body_left : geometry_.T_body_right;
    const Eigen::Isometry3d T_world_body = T_world_cam * T_body_cam.inverse();
    const Eigen::Isometry3d T_body_world = T_world_body.inverse();
    rover.R_body_world = T_body_world.linear().cast<float>();
    rover.t_body_world = T_body_world.translation().cast<float>();
    rover.sphere_world.centre = (T_world_body * state_->rover_sphere_body.centre.cast<double>()).cast<float>();
    rover.sphere_world.radius = state_->rover_sphere_body.radius;
    sh.rover = &rover;
  }
  sh.tracks = tracks_.get();
  sh.track_shape = config_.rover.Shape();
  sh.now_s = static_cast<float>(time_s);
  RadianceView traced = TraceView(sh, state_->camera[cam], T_world_cam);
  RenderedView view;
  // The radiance rides in `image` as CV_32F until Expose() turns it into 8-bit counts.
  view.image = traced.radiance;
  view.depth = traced.depth;
  view.semantic = traced.semantic;
  view.times = traced.times;
  const StageWallClock flare_clock;  // an optical effect: timed as optics
  ApplyFlare(config_.flare, state_->camera[cam], T_world_cam, lighting.SunDirectionWorld(),
             lighting.sun_angular_radius_rad, view.depth, &view.image);  // glare, ghosts, disc, bloom (flare.h)
  view.times.optics_s += flare_clock.Seconds();
  return view;
}

StereoPair StereoRenderer::Render(const Eigen::Isometry3d& T_world_body, const Lighting& lighting,
                                  int64_t frame_index) const {
  return Render(T_world_body, FrameExposure{}, lighting, frame_index);
}

namespace {

/// T_cam_mid_cam_k of one camera for the body poses over the exposure.
std::vector<Eigen::Isometry3d> CameraMotion(const Eigen::Isometry3d& T_world_cam_mid, const Eigen::Isometry3d& T_body_cam,
                                            const std::vector<Eigen::Isometry3d>& T_world_body_during) {
  std::vector<Eigen::Isometry3d> T_mid_during;
  const Eigen::Isometry3d T_mid_world = T_world_cam_mid.inverse();
  for (const Eigen::Isometry3d& T_world_body : T_world_body_during)
    T_mid_during.push_back(T_mid_world * T_world_body * T_body_cam);
  return T_mid_during;
}

}  // namespace

StereoPair StereoRenderer::Render(const Eigen::Isometry3d& T_world_body, const FrameExposure& exposure,
                                  const Lighting& lighting, int64_t frame_index) const {
  return Render(StereoExposure{T_world_body, T_world_body, exposure, exposure}, lighting, frame_index);
}

const std::vector<Eigen::Vector2f>* StereoRenderer::CentreRays(int cam) const {
  if (!state_->camera[cam].HasDistortion()) return nullptr;
  // The pixel centre is sample 0 for an odd spp side and the appended last one for an even side.
  const size_t n = state_->offsets.size();
  return &state_->distorted[cam].xy_per_sample[n == static_cast<size_t>(config_.samples_per_pixel) ? 0 : n - 1];
}

StereoPair StereoRenderer::Render(const StereoExposure& e, const Lighting& lighting, int64_t frame_index) const {
  StereoPair pair;
  const Eigen::Isometry3d& T_body_left = geometry_.T_body_left;
  const Eigen::Isometry3d& T_body_right = geometry_.T_body_right;
  pair.T_world_left = e.T_world_body_left * T_body_left;
  pair.T_world_right = e.T_world_body_right * T_body_right;
  const uint64_t stream = 2 * static_cast<uint64_t>(frame_index);
  pair.left = TraceCamera(0, pair.T_world_left, lighting, stream, e.left.time_s);
  pair.right = TraceCamera(1, pair.T_world_right, lighting, stream + 1, e.right.time_s);
  // One exposure for both cameras (stereo heads share it), metered on the left image.
  const SensorModel& sensor = state_->sensor;
  StageWallClock meter_clock;
  pair.metered_exposure_s = sensor.MeteredExposure(pair.left.image);
  pair.times.exposure_noise_s += meter_clock.Seconds();
  const bool follow = config_.sensor.auto_exposure && e.left.exposure_s > 0.0;
  pair.exposure_s = follow ? e.left.exposure_s : pair.metered_exposure_s;
  // Radiance integrated over each camera's exposure; depth and semantic stay the mid-exposure truth.
  const StageWallClock blur_clock;
  const int taps = config_.sensor.motion_blur_max_taps;
  const bool blur_left = config_.sensor.motion_blur && e.left.T_world_body_during.size() >= 2;
  const bool blur_right = config_.sensor.motion_blur && e.right.T_world_body_during.size() >= 2;
  if (blur_left) {
    pair.left.image = MotionBlur(pair.left.image, pair.left.depth, state_->camera[0],
                                 CameraMotion(pair.T_world_left, T_body_left, e.left.T_world_body_during), taps,
                                 nullptr, CentreRays(0));
  }
  if (blur_right) {
    pair.right.image = MotionBlur(pair.right.image, pair.right.depth, state_->camera[1],
                                  CameraMotion(pair.T_world_right, T_body_right, e.right.T_world_body_during), taps,
                                  nullptr, CentreRays(1));
  }
  if (blur_left || blur_right) pair.times.motion_blur_s += blur_clock.Seconds();
  const double gain = sensor.GainFor(pair.exposure_s);
  for (auto [view, key] : {std::pair{&pair.left, stream}, std::pair{&pair.right, stream + 1}}) {
    const StageWallClock optics_clock;
    const cv::Mat blurred = sensor.ApplyOptics(view->image);
    pair.times.optics_s += optics_clock.Seconds();
    const StageWallClock expose_clock;
    view->image = sensor.Expose(blurred, gain, SensorKey(config_.seed, key));
    pair.times.exposure_noise_s += expose_clock.Seconds();
  }
  pair.times += pair.left.times;
  pair.times += pair.right.times;
  return pair;
}

RenderedView StereoRenderer::RenderView(const Eigen::Isometry3d& T_world_cam, const Lighting& lighting,
                                        uint64_t noise_stream) const {
  RenderedView view = TraceRadiance(T_world_cam, lighting, noise_stream);
  const double gain = state_->sensor.ExposureFor(view.image);
  view.image = state_->sensor.Expose(state_->sensor.ApplyOptics(view.image), gain, SensorKey(config_.seed, noise_stream));
  return view;
}

}  // namespace regolith::sim
