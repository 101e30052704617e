#pragma once
// A continuous procedural albedo field evaluated at any surface point (DESIGN.md §4 terrain/).
#include <Eigen/Core>
#include <cstdint>

namespace regolith::terrain {

struct AlbedoConfig {
  double mean = 0.12;            ///< mean ground albedo [0..1] (basalt ~0.1, lunar highland ~0.25)
  double large_scale_m = 4.0;    ///< wavelength of the coarsest octave [m]
  double large_contrast = 0.25;  ///< relative amplitude of the multi-octave variation [-]
  int octaves = 7;               ///< octaves of the multi-scale field [-]
  double speckle_scale_m = 0.006;  ///< wavelength of the fine regolith speckle [m]
  double speckle_contrast = 0.35;  ///< relative amplitude of the speckle [-]
};

class AlbedoField {
 public:
  AlbedoField() = default;
  AlbedoField(const AlbedoConfig& config, uint64_t seed);
  /// Ground albedo at world point p [m]; in [0.01, 1].
  float At(const Eigen::Vector3f& p_world) const;
  /// Albedo of a rock surface point given the rock's own mean albedo.
  float RockAt(const Eigen::Vector3f& p_world, float rock_mean) const;
  const AlbedoConfig& config() const { return config_; }

 private:
  AlbedoConfig config_;
  uint64_t seed_ = 0;
};

}  // namespace regolith::terrain
