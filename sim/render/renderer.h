#pragma once
// Stereo renderer: Embree raytracing of the terrain, sun + sky shading, sensor model, ground truth.
#include <opencv2/core.hpp>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>

#include "sim/render/camera.h"
#include "sim/render/shading.h"
#include "terrain/terrain.h"

namespace regolith::sim {

enum class Brdf { kLambert, kOrenNayar, kLommelSeeliger, kHapke };
/// "lambert" | "oren_nayar" | "lommel_seeliger" | "hapke"; throws std::invalid_argument otherwise.
Brdf ParseBrdf(const std::string& name);
std::string BrdfName(Brdf brdf);

struct Lighting {
  double sun_azimuth_rad = 2.356;     ///< clockwise from north (y) towards east (x) [rad]
  double sun_elevation_rad = 0.611;   ///< above the horizon, must be > 0 [rad]
  double sun_angular_radius_rad = 0.0;  ///< 0 = hard shadows; > 0 soft (sun disc ~0.0047) [rad]
  double sky_ambient = -1.0;          ///< sky irradiance / sun's; < 0 = take the terrain preset's [-]
  bool IsValid(std::string* why) const;
  Eigen::Vector3d SunDirectionWorld() const;  ///< unit vector towards the sun
};

struct SensorConfig {
  bool auto_exposure = true;      ///< scale so the 99th-percentile radiance maps to ~90 % full well
  double exposure = 1.0;          ///< fixed: electrons = exposure · full_well · L/E_sun, if !auto [-]
  double full_well_e = 10000.0;   ///< electrons at saturation [e-]
  double read_noise_e = 12.0;     ///< read noise standard deviation [e-]
  double gamma = 1.0 / 2.2;       ///< output gamma [-]
  double vignetting = 0.0;        ///< cos^4-style falloff strength at the corners, 0 = off [-]
  bool noise = true;              ///< shot + read + quantization noise on
};

/// How sun visibility is found: a per-sun-direction visibility map over the heightfield vertices
/// (ground) + shadow rays (rocks, walls), or one shadow ray per sample everywhere (exact).
enum class ShadowMode { kSunMap, kRays };

struct RenderConfig {
  Brdf brdf = Brdf::kHapke;
  BrdfParams brdf_params;
  int samples_per_pixel = 1;      ///< supersampling per axis squared: 1, 4, 9, ... [-]
  ShadowMode shadows = ShadowMode::kSunMap;
  int soft_shadow_samples = 8;    ///< sun-map rays per vertex when the sun has an angular radius [-]
  SensorConfig sensor;
  uint64_t seed = 42;             ///< noise seed; frame noise derives from (seed, frame, camera)
  bool IsValid(std::string* why) const;
};

struct RenderedView {
  cv::Mat image;     ///< CV_8UC1 grey
  cv::Mat depth;     ///< CV_32FC1 z-depth [m], 0 where nothing was hit
  cv::Mat semantic;  ///< CV_8UC1 terrain::SurfaceId, 0 = sky/nothing
};

struct StereoPair {
  RenderedView left;
  RenderedView right;
  Eigen::Isometry3d T_world_left;
  Eigen::Isometry3d T_world_right;
};

class RayScene;
class SunVisibilityMap;

class StereoRenderer {
 public:
  StereoRenderer(const terrain::Terrain& terrain, StereoRigConfig rig, RenderConfig config);
  ~StereoRenderer();
  StereoRenderer(const StereoRenderer&) = delete;
  StereoRenderer& operator=(const StereoRenderer&) = delete;

  /// Renders both cameras for the body pose T_world_body; frame_index seeds the sensor noise.
  StereoPair Render(const Eigen::Isometry3d& T_world_body, const Lighting& lighting,
                    int64_t frame_index) const;
  /// Renders one camera at an arbitrary pose (camera frame OpenCV convention).
  RenderedView RenderView(const Eigen::Isometry3d& T_world_cam, const Lighting& lighting,
                          uint64_t noise_stream) const;
  /// One view before the sensor: `image` is CV_32FC1 radiance L/E_sun (radiometric ground truth);
  /// depth and semantic as in RenderView. noise_stream only seeds the soft-shadow jitter.
  RenderedView TraceRadiance(const Eigen::Isometry3d& T_world_cam, const Lighting& lighting,
                             uint64_t noise_stream) const;
  /// Builds (or reuses) the sun visibility map for this lighting; Render calls it itself, a
  /// benchmark calls it first to time the per-pass cost separately. No-op for ShadowMode::kRays.
  void PrepareLighting(const Lighting& lighting) const;
  const StereoRigConfig& rig() const { return rig_; }
  const RenderConfig& config() const { return config_; }
  const RayScene& scene() const { return *scene_; }

 private:
  const terrain::Terrain& terrain_;
  StereoRigConfig rig_;
  RenderConfig config_;
  std::unique_ptr<RayScene> scene_;
  struct State;  // reflectance, sensor, ray tables, the sun-map cache (renderer.cpp)
  std::unique_ptr<State> state_;
};

}  // namespace regolith::sim
