// Issue 14: rendered images carry natural image statistics. On every terrain preset and sun
// elevation, the left image's radially averaged power spectrum falls as f^-alpha with alpha in
// [1.6, 3.0] over 0.02-0.4 cycles/px (natural photographs: Tolhurst, Tadmor & Chao 1992), the
// range `regolith bench realism` prints as power_spectrum_alpha, at the same views.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/motion/trajectory.h"
#include "sim/render/image_statistics.h"
#include "sim/render/renderer.h"
#include "terrain/terrain.h"

namespace regolith::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

class PresetImageStatistics : public ::testing::TestWithParam<terrain::Preset> {};

TEST_P(PresetImageStatistics, PowerSpectrumAlphaIsThatOfNaturalImagesAtEverySunElevation) {
  const terrain::Terrain t = terrain::Generate(terrain::MakePresetConfig(GetParam(), 42, 40.0));
  RenderConfig config;
  config.seed = 42;
  const StereoRigConfig rig;
  const StereoRenderer renderer(t, rig, config);
  struct View { double x, y, yaw_deg; };
  for (const View& view : {View{0.0, 0.0, 30.0}, View{6.0, -4.0, 200.0}}) {
    Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
    T_world_body.linear() = Eigen::AngleAxisd(view.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T_world_body.translation() = Eigen::Vector3d(view.x, view.y, t.GroundHeight(view.x, view.y) + PathConfig{}.body_height_m);
    for (double elevation_deg : {20.0, 40.0, 60.0}) {
      Lighting sun;
      sun.sun_azimuth_rad = 135.0 * kDeg;
      sun.sun_elevation_rad = elevation_deg * kDeg;
      const PowerSpectrumFit fit = FitPowerSpectrum(renderer.Render(T_world_body, sun, 0).left.image);
      const std::string where = terrain::PresetName(GetParam()) + " view (" + std::to_string(view.x) + ", " +
                                std::to_string(view.y) + ") sun elevation " + std::to_string(elevation_deg);
      ASSERT_TRUE(fit.ok) << where << ": " << fit.reason;
      std::printf("[ measured ] %s: power_spectrum_alpha %.2f (r2 %.3f)\n", where.c_str(), fit.alpha, fit.r2);
      EXPECT_GE(fit.alpha, 1.6) << where << ": nearly white, as per-pixel speckle makes it";
      EXPECT_LE(fit.alpha, 3.0) << where << ": smoother than natural images";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetImageStatistics,
                         ::testing::Values(terrain::Preset::kLab, terrain::Preset::kEtna, terrain::Preset::kLunar,
                                           terrain::Preset::kMars),
                         [](const auto& info) { return terrain::PresetName(info.param); });

}  // namespace
}  // namespace regolith::sim
