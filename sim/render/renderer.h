#pragma once
// Stereo renderer: Embree raytracing of the terrain, sun + sky shading, sensor model, ground truth.
#include <opencv2/core.hpp>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/render/camera.h"
#include "sim/render/render_timings.h"
#include "sim/render/flare.h"
#include "sim/render/rover_body.h"
#include "sim/render/shading.h"
#include "terrain/terrain.h"

namespace regolith::sim {

enum class Brdf { kLambert, kOrenNayar, kLommelSeeliger, kHapke };
/// "lambert" | "oren_nayar" | "lommel_seeliger" | "hapke"; throws std::invalid_argument otherwise.
Brdf ParseBrdf(const std::string& name);
std::string BrdfName(Brdf brdf);
const terrain::config::EnumNames<Brdf>& BrdfNames();

struct Lighting {
  double sun_azimuth_rad = 2.356;     ///< clockwise from north (y) towards east (x) [rad]
  double sun_elevation_rad = 0.611;   ///< above the horizon, must be > 0 [rad]
  double sun_angular_radius_rad = 0.0;  ///< 0 = hard shadows; > 0 soft (sun disc ~0.0047) [rad]
  double sky_ambient = -1.0;          ///< sky irradiance / sun's; < 0 = take the terrain preset's [-]
  template <class V>
  void VisitFields(V& v) {
    using terrain::config::Bound;
    v.Angle("sun_azimuth_deg", sun_azimuth_rad, Bound::Closed(-360.0, 720.0), "clockwise from north (y) towards east (x)");
    v.Angle("sun_elevation_deg", sun_elevation_rad, Bound::OpenClosed(0.0, 90.0), "above the horizon");
    v.Angle("sun_angular_radius_deg", sun_angular_radius_rad, Bound::Closed(0.0, 10.0),
            "0 = hard shadows; > 0 soft (the sun's disc is 0.27)");
    v.Num("sky_ambient", sky_ambient, "-", Bound::Any(), "sky irradiance / sun's; < 0 = the terrain preset's");
  }
  bool IsValid(std::string* why) const;  ///< = config::Validate
  Eigen::Vector3d SunDirectionWorld() const;  ///< unit vector towards the sun
};

/// Optics and exposure (issue 14). Exposure time t relates to the signal by
/// electrons = full_well · (t / saturation_time_s) · L/E_sun.
struct SensorConfig {
  bool auto_exposure = true;      ///< meter so the 99th-percentile radiance maps to ~90 % full well
  double exposure = 1.0;          ///< fixed exposure as t / saturation_time_s, if !auto [-]
  double full_well_e = 10000.0;   ///< electrons at saturation [e-]
  double read_noise_e = 12.0;     ///< read noise standard deviation [e-]
  double gamma = 1.0 / 2.2;       ///< output gamma [-]
  double vignetting = 1.0;        ///< strength of natural cos^4 vignetting, 0 = off, 1 = full cos^4 [-]
  bool noise = true;              ///< shot + read + quantization noise on
  /// Lens + pixel MTF50 (Gaussian PSF, sigma = sqrt(ln 2 / 2) / (pi · MTF50)); 0 = perfect optics.
  /// 0.3 cycles/px: a good machine-vision lens on a 5-7 um pixel (Imatest MTF50 0.25-0.35).
  double mtf50_cycles_px = 0.3;   ///< [cycles/px]
  /// Exposure time at which L/E_sun = 1 fills the full well (sensor + aperture sensitivity):
  /// 0.2 ms gives 1-2 ms on bright lunar regolith and ~5 ms on dark Etna basalt in full sun.
  double saturation_time_s = 2e-4;  ///< [s]
  double min_exposure_s = 2e-5;   ///< shortest exposure auto-exposure may choose [s]
  double max_exposure_s = 0.03;   ///< longest exposure auto-exposure may choose [s]
  /// Auto-exposure response: log exposure follows the metered one with this time constant, from
  /// the frames before (a real AE loop meters frame k and applies it to frame k+1). 0 = instant.
  double exposure_time_constant_s = 0.5;  ///< [s]
  bool motion_blur = true;        ///< integrate the image over the exposure along the true motion
  int motion_blur_max_taps = 24;  ///< most sub-exposure samples per pixel of the blur [-]
  template <class V>
  void VisitFields(V& v) {
    using terrain::config::Bound;
    v.Flag("auto_exposure", auto_exposure, "meter so the 99th-percentile radiance maps to ~90 % full well");
    v.Num("exposure", exposure, "-", Bound::Positive(), "fixed exposure as t / saturation_time_s, if not auto");
    v.Num("full_well_e", full_well_e, "e-", Bound::Positive(), "electrons at saturation");
    v.Num("read_noise_e", read_noise_e, "e-", Bound::NonNegative(), "read noise standard deviation");
    v.Num("gamma", gamma, "-", Bound::Positive(), "output gamma");
    v.Num("vignetting", vignetting, "-", Bound::Closed(0.0, 1.0), "strength of natural cos^4 vignetting (0 = off)");
    v.Flag("noise", noise, "shot + read + quantization noise");
    v.Num("mtf50_cycles_px", mtf50_cycles_px, "cycles/px", Bound::Closed(0.0, 0.5),
          "lens + pixel MTF50 of a Gaussian PSF: 0 = perfect optics, else >= 0.05");
    v.Num("saturation_time_s", saturation_time_s, "s", Bound::Positive(), "exposure time at which L/E_sun = 1 fills the full well");
    v.Num("min_exposure_s", min_exposure_s, "s", Bound::Positive(), "shortest exposure auto-exposure may choose");
    v.Num("max_exposure_s", max_exposure_s, "s", Bound::OpenClosed(0.0, 1.0), "longest exposure auto-exposure may choose (>= min_exposure_s)");
    v.Num("exposure_time_constant_s", exposure_time_constant_s, "s", Bound::NonNegative(),
          "auto-exposure response time constant (0 = instant)");
    v.Flag("motion_blur", motion_blur, "integrate the image over the exposure along the true motion");
    v.Num("motion_blur_max_taps", motion_blur_max_taps, "-", Bound::Closed(2, 256), "most sub-exposure samples per pixel of the blur");
  }
  bool IsValid(std::string* why) const;  ///< bounds + MTF50 0 or >= 0.05, max >= min exposure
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
  FlareConfig flare;              ///< lens flare, veiling glare and bloom near the sun (issue 33)
  RoverBodyConfig rover;          ///< the rover's own body and its shadow (issue 33)
  uint64_t seed = 42;             ///< noise seed; frame noise derives from (seed, frame, camera)
  /// Smooth normals, sub-grid micro-relief and footprint-limited albedo (issue 12); false =
  /// Embree's facet normals and full albedo detail, the earlier look, kept for A/B benches.
  bool smooth_shading = true;
  /// `seed` is not listed: a scenario derives it from its own seed.
  template <class V>
  void VisitFields(V& v) {
    using terrain::config::Bound;
    v.Enum("brdf", brdf, BrdfNames(), "surface reflectance model");
    v.Sub("brdf_params", brdf_params);
    v.Num("spp", samples_per_pixel, "-", Bound::Closed(1, 64), "supersamples per pixel: a square 1, 4, 9, ... 64");
    v.Enum("shadows", shadows, ShadowModeNames(), "sun visibility: per-sun heightfield map + shadow rays, or shadow rays only");
    v.Num("soft_shadow_samples", soft_shadow_samples, "-", Bound::Closed(1, 64), "sun-map rays per vertex when the sun has an angular radius");
    v.Flag("smooth_shading", smooth_shading, "smooth normals, micro-relief and footprint-limited albedo (false: facets)");
    v.Sub("sensor", sensor);
    v.Sub("flare", flare);
    v.Sub("rover", rover);
  }
  static const terrain::config::EnumNames<ShadowMode>& ShadowModeNames();
  bool IsValid(std::string* why) const;  ///< bounds + spp a square + every section's IsValid
};

struct RenderedView {
  cv::Mat image;     ///< CV_8UC1 grey
  cv::Mat depth;     ///< CV_32FC1 z-depth [m], 0 where nothing was hit
  cv::Mat semantic;  ///< CV_8UC1 terrain::SurfaceId, 0 = sky/nothing
  RenderStageTimes times;  ///< where this view's rendering time went (measured, not asserted)
};

struct StereoPair {
  RenderedView left;
  RenderedView right;
  Eigen::Isometry3d T_world_left;   ///< mid-exposure pose (depth and semantic are exactly its)
  Eigen::Isometry3d T_world_right;  ///< mid-exposure pose
  double exposure_s = 0.0;          ///< exposure time of this frame [s]
  double metered_exposure_s = 0.0;  ///< exposure the meter asks for on this frame's scene [s]
  RenderStageTimes times;           ///< both views' stage times, wall seconds (measured)
};

/// How one frame is exposed: the time, and the body poses at uniform times over it (first at
/// the start of the exposure, last at its end; empty = the body stands still).
struct FrameExposure {
  double exposure_s = 0.0;  ///< <= 0: the metered exposure of this very frame (instant auto) [s]
  std::vector<Eigen::Isometry3d> T_world_body_during;
  double time_s = 0.0;      ///< sequence time at mid-exposure: the wheel tracks crossed before it show [s]
};

/// What each camera of a pair sees: the body pose at its own mid-exposure and the poses over its
/// exposure. The same for a synchronised pair; the right camera's later under a trigger skew.
/// Both share left.exposure_s (one exposure for the head).
struct StereoExposure {
  Eigen::Isometry3d T_world_body_left = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_body_right = Eigen::Isometry3d::Identity();
  FrameExposure left;
  FrameExposure right;
};

class RayScene;
class SunVisibilityMap;

class StereoRenderer {
 public:
  StereoRenderer(const terrain::Terrain& terrain, StereoRigConfig rig, RenderConfig config);
  /// Renders with `geometry` (the true rig: per-camera intrinsics and poses) instead of
  /// rig.Geometry(); `rig` keeps the nominal description.
  StereoRenderer(const terrain::Terrain& terrain, StereoRigConfig rig, RenderConfig config, RigGeometry geometry);
  /// As above, with the rover's wheel contacts in the body frame (the path's footprint,
  /// sim::motion::WheelContactsBody): required when config.rover.shadow is on; and its wheel
  /// tracks over the whole drive: required when config.rover.tracks is on.
  StereoRenderer(const terrain::Terrain& terrain, StereoRigConfig rig, RenderConfig config, RigGeometry geometry,
                 const std::array<Eigen::Vector3d, 4>& wheel_contacts_body,
                 std::shared_ptr<const WheelTracks> tracks = nullptr);
  ~StereoRenderer();
  StereoRenderer(const StereoRenderer&) = delete;
  StereoRenderer& operator=(const StereoRenderer&) = delete;

  /// Renders both cameras for the body pose T_world_body; frame_index seeds the sensor noise.
  StereoPair Render(const Eigen::Isometry3d& T_world_body, const Lighting& lighting,
                    int64_t frame_index) const;
  /// Renders both cameras at the mid-exposure body pose T_world_body, exposed as `exposure`
  /// says, motion-blurred along exposure.T_world_body_during (when the sensor's motion_blur is on).
  StereoPair Render(const Eigen::Isometry3d& T_world_body, const FrameExposure& exposure,
                    const Lighting& lighting, int64_t frame_index) const;
  /// Renders each camera at its own body pose and exposure (stereo trigger skew).
  StereoPair Render(const StereoExposure& exposure, const Lighting& lighting, int64_t frame_index) const;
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
  const RigGeometry& geometry() const { return geometry_; }  ///< the rig that renders
  const RenderConfig& config() const { return config_; }
  const RayScene& scene() const { return *scene_; }

 private:
  const terrain::Terrain& terrain_;
  StereoRigConfig rig_;
  RigGeometry geometry_;
  RenderConfig config_;
  std::unique_ptr<RayScene> scene_;
  /// The undistorted normalised ray of every pixel centre of camera `cam` (0 left, 1 right), or
  /// null for an undistorted camera: the motion blur's table.
  const std::vector<Eigen::Vector2f>* CentreRays(int cam) const;
  struct State;  // reflectance, sensor, ray tables, the sun-map cache (renderer.cpp)
  std::unique_ptr<State> state_;
  RenderedView TraceCamera(int cam, const Eigen::Isometry3d& T_world_cam, const Lighting& lighting,
                           uint64_t noise_stream, double time_s = 0.0) const;
  std::shared_ptr<const WheelTracks> tracks_;
  void Init(const terrain::Mesh& rover_body);
};

}  // namespace regolith::sim
