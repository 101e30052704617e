// Micro-relief (issue 12): the sub-grid bump is the analytic slope of exactly the fBm octaves the
// grid leaves out, and it fades out below the sampling footprint.
#include <gtest/gtest.h>

#include <cmath>

#include "terrain/micro_relief.h"
#include "terrain/noise.h"
#include "terrain/terrain.h"

namespace regolith::terrain {
namespace {

/// Height of fBm octaves [first, first + count) of the terrain's relief at (x, y) [m].
double OctaveHeight(const FbmRelief& f, int count, double x, double y) {
  const float all = noise::Fbm2(static_cast<float>(x), static_cast<float>(y), f.wavelength_m, f.grid_octaves + count,
                                f.gain, f.seed);
  const float grid = noise::Fbm2(static_cast<float>(x), static_cast<float>(y), f.wavelength_m, f.grid_octaves, f.gain,
                                 f.seed);
  return f.scale_m * (static_cast<double>(all) - grid);
}

TEST(MicroRelief, IsTheSlopeOfTheFbmOctavesBelowTheGrid) {
  TerrainConfig c = MakePresetConfig(Preset::kLunar, 5, 8.0);
  c.resolution_m = 0.04;
  const FbmRelief f = MakeFbmRelief(c);
  ASSERT_EQ(f.grid_octaves, 8) << "16 m down to 6.25 cm, the last octave longer than 3 cells of 4 cm";
  const MicroRelief relief(f);
  ASSERT_GE(relief.octaves(), 4);
  // Footprint = a third of octave 3's wavelength: octaves 0..3 at full weight, 4.. dropped.
  const double lambda3 = f.wavelength_m / std::ldexp(1.0, f.grid_octaves + 3);
  const float footprint = static_cast<float>(lambda3 / 3.0);
  const double h = 1e-4;
  int checked = 0;
  for (double x = -1.3; x < 1.5; x += 0.37)
    for (double y = -0.9; y < 1.2; y += 0.41) {
      const Eigen::Vector2f s = relief.Slope(static_cast<float>(x), static_cast<float>(y), footprint);
      const double sx = (OctaveHeight(f, 4, x + h, y) - OctaveHeight(f, 4, x - h, y)) / (2 * h);
      const double sy = (OctaveHeight(f, 4, x, y + h) - OctaveHeight(f, 4, x, y - h)) / (2 * h);
      EXPECT_NEAR(s.x(), sx, 0.01 * std::abs(sx) + 2e-4) << "dz/dx at (" << x << ", " << y << ")";
      EXPECT_NEAR(s.y(), sy, 0.01 * std::abs(sy) + 2e-4) << "dz/dy at (" << x << ", " << y << ")";
      ++checked;
    }
  EXPECT_GT(checked, 30);
}

TEST(MicroRelief, FadesBelowTheFootprintAndIsEmptyByDefault) {
  const MicroRelief relief(MakeFbmRelief(MakePresetConfig(Preset::kEtna, 3, 8.0)));
  const Eigen::Vector2f full = relief.Slope(0.31f, -0.72f, 0.0f), fine = relief.Slope(0.31f, -0.72f, 1e-4f);
  EXPECT_GT(full.norm(), 0.0f);
  EXPECT_EQ(full, fine) << "a footprint below every octave's Nyquist limit keeps all of them";
  // A footprint of half the coarsest sub-grid wavelength is below two samples per wavelength.
  const FbmRelief f = MakeFbmRelief(MakePresetConfig(Preset::kEtna, 3, 8.0));
  const float coarsest = f.wavelength_m / std::ldexp(1.0f, f.grid_octaves);
  EXPECT_EQ(relief.Slope(0.31f, -0.72f, 0.5f * coarsest), Eigen::Vector2f::Zero()) << "nothing left to resolve";
  EXPECT_EQ(MicroRelief().Slope(0.31f, -0.72f, 0.0f), Eigen::Vector2f::Zero());
  EXPECT_EQ(MicroRelief().octaves(), 0);
}

}  // namespace
}  // namespace regolith::terrain
