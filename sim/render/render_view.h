#pragma once
// The per-view kernel of StereoRenderer: 8x8 pixel tiles in TBB, each as 16-wide packets of
// primary rays, shaded per hit (albedo field, BRDF, sun visibility, sky ambient) into a float
// radiance image plus the ground truth (z-depth, semantic id). Internal to sim/render.
#include <opencv2/core.hpp>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

#include "sim/render/camera.h"
#include "sim/render/ray_scene.h"
#include "sim/render/rover_body.h"
#include "sim/render/render_timings.h"
#include "sim/render/shading.h"
#include "sim/render/sun_map.h"
#include "terrain/terrain.h"

namespace regolith::sim {

/// Normalised image coordinates (x/z, y/z) of every pixel for one sub-pixel offset, through the
/// inverse distortion; only built for distorted cameras (pinhole rays are computed on the fly).
struct DistortedRayTable {
  std::vector<std::vector<Eigen::Vector2f>> xy_per_sample;  ///< [sample][v * width + u]
};

/// Sub-pixel offsets [px]: the n x n stratified shading samples (n = spp_side), the pixel centre
/// first when n is odd; when n is even the centre is appended as a ground-truth-only sample.
std::vector<Eigen::Vector2f> SubPixelOffsets(int spp_side);
DistortedRayTable BuildDistortedRays(const PinholeCamera& camera, const std::vector<Eigen::Vector2f>& offsets);

/// The rover's pose for one view, for its shadow (rover_body.h): the world -> body transform of
/// the sun rays and the body's bounding sphere in world coordinates.
struct RoverPose {
  Eigen::Matrix3f R_body_world = Eigen::Matrix3f::Identity();
  Eigen::Vector3f t_body_world = Eigen::Vector3f::Zero();
  BoundingSphere sphere_world;
};

struct ViewShading {
  const RayScene* scene = nullptr;
  const terrain::Terrain* terrain = nullptr;
  const Reflectance* reflectance = nullptr;
  const SunVisibilityMap* sun_map = nullptr;  ///< nullptr = one shadow ray per sample everywhere
  const DistortedRayTable* distorted = nullptr;  ///< nullptr = pinhole
  std::vector<Eigen::Vector2f> offsets;       ///< SubPixelOffsets(spp_side) [px]
  int shading_samples = 1;                    ///< the first shading_samples offsets are averaged
  Eigen::Vector3f sun_dir = Eigen::Vector3f::UnitZ();  ///< unit, towards the sun
  float sun_radius_rad = 0.0f;                ///< > 0: jittered shadow rays (soft shadows)
  float sky_ambient = 0.0f;                   ///< sky irradiance / sun's [-]
  float sky_horizon_ratio = 1.0f;             ///< sky radiance at the horizon / zenith (SkyRadiance) [-]
  uint64_t jitter_key = 0;                    ///< seeds the sun-disc jitter
  /// Non-null: the scene's rover body casts its shadow; sun rays from hits whose ray meets the
  /// body's bounding sphere are tested against it (RayScene::OccludedByRover16).
  const RoverPose* rover = nullptr;
  /// Non-null: ground points in a wheel track crossed before now_s shade as the rut (wheel_tracks.h).
  const WheelTracks* tracks = nullptr;
  TrackShape track_shape;
  float now_s = 0.0f;                         ///< sequence time of this view [s]
  /// Smooth normals, micro-relief bump and band-limited albedo (issue 12); false = Embree's
  /// facet normals and full-detail albedo, the look before (kept for A/B benches).
  bool smooth_shading = true;
};

struct RadianceView {
  cv::Mat radiance;  ///< CV_32FC1, L / E_sun
  cv::Mat depth;     ///< CV_32FC1 z-depth [m], 0 = nothing hit
  cv::Mat semantic;  ///< CV_8UC1 terrain::SurfaceId, 0 = nothing
  RenderStageTimes times;  ///< primary, shading, shadows, far field of this view (measured)
};

/// Radiance (L / E_sun) of the sky seen along world direction d (any length): the gradient
/// L(μ) = L_z·(1 + (ρ − 1)(1 − μ)²) in μ = sin(elevation), clamped at the horizon, with
/// L_z = sky_ambient / (π(1 + (ρ − 1)/6)) so that ∫ L μ dω over the sky stays sky_ambient.
float SkyRadiance(float sky_ambient, float horizon_ratio, const Eigen::Vector3f& d);

RadianceView TraceView(const ViewShading& shading, const PinholeCamera& camera,
                       const Eigen::Isometry3d& T_world_cam);

}  // namespace regolith::sim
