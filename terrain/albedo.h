#pragma once
// A continuous procedural albedo field evaluated at any surface point (DESIGN.md §4 terrain/).
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "terrain/config_fields.h"
#include "terrain/noise_simd.h"

namespace regolith::terrain {

struct AlbedoConfig {
  double mean = 0.12;            ///< mean ground albedo [0..1] (basalt ~0.1, lunar highland ~0.25)
  double large_scale_m = 4.0;    ///< wavelength of the coarsest octave [m]
  double large_contrast = 0.25;  ///< relative amplitude of the multi-octave variation [-]
  int octaves = 6;               ///< octaves of the multi-scale field (4 per SIMD pass with speckle) [-]
  double speckle_scale_m = 0.006;  ///< wavelength of the fine regolith speckle [m]
  double speckle_contrast = 0.35;  ///< relative amplitude of the speckle [-]
  double pebble_scale_m = 0.03;    ///< cell size of the pebble layer (a second layer at 0.4×) [m]
  double pebble_density = 0.45;    ///< probability that a pebble cell holds a pebble [0..1]
  double pebble_contrast = 0.45;   ///< largest relative albedo offset of a pebble [-]
  double rock_scale_m = 0.04;      ///< wavelength of the coarsest rock-surface texture octave [m]
  double rock_contrast = 0.3;      ///< relative amplitude of the rock-surface texture [-]
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Num("mean", mean, "-", Bound::OpenClosed(0.0, 1.0), "mean ground albedo (basalt ~0.1, lunar highland ~0.25)");
    v.Num("large_scale_m", large_scale_m, "m", Bound::Positive(), "wavelength of the coarsest octave");
    v.Num("large_contrast", large_contrast, "-", Bound::NonNegative(), "relative amplitude of the multi-octave variation");
    v.Num("octaves", octaves, "-", Bound::Closed(1, 16), "octaves of the multi-scale field");
    v.Num("speckle_scale_m", speckle_scale_m, "m", Bound::Positive(), "wavelength of the fine regolith speckle");
    v.Num("speckle_contrast", speckle_contrast, "-", Bound::NonNegative(), "relative amplitude of the speckle");
    v.Num("pebble_scale_m", pebble_scale_m, "m", Bound::Positive(), "cell size of the pebble layer (a second layer at 0.4x)");
    v.Num("pebble_density", pebble_density, "-", Bound::Closed(0.0, 1.0), "probability that a pebble cell holds a pebble");
    v.Num("pebble_contrast", pebble_contrast, "-", Bound::NonNegative(), "largest relative albedo offset of a pebble");
    v.Num("rock_scale_m", rock_scale_m, "m", Bound::Positive(), "wavelength of the coarsest rock-surface texture octave");
    v.Num("rock_contrast", rock_contrast, "-", Bound::NonNegative(), "relative amplitude of the rock-surface texture");
  }
  bool IsValid(std::string* why) const;  ///< = config::Validate
};

class AlbedoField {
 public:
  AlbedoField() = default;
  AlbedoField(const AlbedoConfig& config, uint64_t seed);
  /// Ground albedo at world point p [m]; in [0.01, 1]. Band-limited to a sample spacing of
  /// footprint_m on the surface: a layer's weight fades from 1 at a wavelength (pebble cell) of
  /// three footprints to 0 at two, so detail finer than the pixel cannot alias (0 = all detail).
  float At(const Eigen::Vector3f& p_world, float footprint_m = 0.0f) const;
  /// Albedo of a rock surface point given the rock's own mean albedo, band-limited as At().
  float RockAt(const Eigen::Vector3f& p_world, float rock_mean, float footprint_m = 0.0f) const;
  const AlbedoConfig& config() const { return config_; }

 private:
  AlbedoConfig config_;
  uint64_t seed_ = 0;
  // Derived once in the constructor so At() is only arithmetic and hashing.
  static constexpr int kMaxLaneGroups = 5;  // 16 fBm octaves + 2 speckle octaves, 4 per group
  noise::Lanes4 lanes_[kMaxLaneGroups];     // fBm and speckle octaves with their weights
  int lane_groups_ = 0;
  uint32_t layer_seed_[7] = {};
  float inv_speckle_ = 0.0f;   // 1 / speckle_scale_m
  float inv_pebble_ = 0.0f;    // 1 / pebble_scale_m
  float inv_rock_ = 0.0f;      // 1 / rock_scale_m
  bool avx2_ = false;          // noise::HasAvx2(), looked up once
};

}  // namespace regolith::terrain
