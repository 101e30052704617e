#pragma once
// The heightfield's fBm continued below the grid as a bump (issue 12): the octaves too fine for
// the mesh (wavelength < 3 grid cells) are never triangulated, but their slope is evaluated
// analytically at the hit point and tilts the shading normal, so ground at 1 m still shows the
// grain-scale relief the sun rakes across. Octaves finer than the pixel footprint fade out.
#include <Eigen/Core>

#include <cstdint>

#include "terrain/noise_simd.h"

namespace regolith::terrain {

struct TerrainConfig;

/// The parameters of the heightfield's fBm (terrain::Generate samples it on the grid; the
/// micro-relief continues it): height = scale · Fbm2(x, y, wavelength_m, grid_octaves, gain, seed).
struct FbmRelief {
  uint32_t seed = 0;          ///< seed of octave 0 (octave i: seed + 0x9e37·i, as noise::Fbm2)
  float wavelength_m = 1.0f;  ///< wavelength of octave 0 [m]
  float gain = 0.5f;          ///< amplitude ratio between successive octaves (the roughness) [-]
  float scale_m = 0.0f;       ///< height per unit of the octave sum [m]
  int grid_octaves = 1;       ///< octaves on the grid: the finest is >= 3 cells long [-]
};
FbmRelief MakeFbmRelief(const TerrainConfig& config);

class MicroRelief {
 public:
  static constexpr int kMaxOctaves = 8;  ///< sub-grid octaves kept (two SIMD passes) [-]
  static constexpr float kMinWavelengthM = 0.0005f;  ///< finer octaves are never generated [m]

  MicroRelief() = default;  ///< no relief: a zero slope everywhere
  explicit MicroRelief(const FbmRelief& fbm);
  /// Slope (dz/dx, dz/dy) of the sub-grid octaves at world (x, y) [-]. Octave weights fade from 1
  /// at a wavelength of 3 footprints to 0 at 2 (the Nyquist limit of samples footprint_m apart).
  Eigen::Vector2f Slope(float x, float y, float footprint_m) const;
  int octaves() const { return octaves_; }

 private:
  noise::Lanes4 lanes_[2];       // octave frequency, offset, seed; weight = amplitude · frequency
  float wavelength_[kMaxOctaves] = {};  // [m]
  int octaves_ = 0;
};

}  // namespace regolith::terrain
