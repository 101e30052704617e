// `regolith bench realism`: do rendered images carry what the SLAM front end needs (issue 2)?
// Per preset x sun elevation x pose: ORB features on the left image and their spread over an
// 8x6 grid; SGM (the SLAM's own StereoSGBM settings) valid fraction on ground pixels closer than
// 6 m and its median absolute error against the ground-truth disparity f·b/z; and the exponent α
// of the left image's radially averaged power spectrum P ∝ f^-α over 0.02-0.4 cycles/px (issue 14).
#include <opencv2/features2d.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sim/render/image_statistics.h"
#include "sim/render/renderer.h"
#include "slam/frontend/stereo_depth.h"
#include "terrain/terrain.h"
#include "tools/regolith/bench.h"
#include "tools/regolith/render_io.h"

namespace {

namespace sim = regolith::sim;
namespace terrain = regolith::terrain;
constexpr double kDeg = M_PI / 180.0;

struct RealismArgs {
  std::vector<std::string> presets = {"lab", "etna", "lunar", "mars"};
  std::vector<double> elevations_deg = {20, 40, 60};
  uint64_t seed = 42;
  double size_m = 40.0;
  std::string brdf = "hapke";
  bool flat_shading = false;
  bool ideal_optics = false;  ///< no PSF, no vignetting: the sensor before issue 14
};

struct Figures {
  int orb = 0;
  double grid_coverage = 0.0, sgm_valid = 0.0, sgm_median_err_px = 0.0;
  double alpha = 0.0;  ///< power_spectrum_alpha of the left image [-]
};

Figures Measure(const sim::StereoPair& pair, const sim::StereoRigConfig& rig) {
  Figures f;
  std::vector<cv::KeyPoint> keypoints;
  cv::ORB::create(5000)->detect(pair.left.image, keypoints);
  f.orb = static_cast<int>(keypoints.size());
  std::vector<int> cells(48, 0);
  for (const cv::KeyPoint& k : keypoints) {
    const int cx = std::min(7, static_cast<int>(k.pt.x * 8 / rig.width));
    const int cy = std::min(5, static_cast<int>(k.pt.y * 6 / rig.height));
    ++cells[cy * 8 + cx];
  }
  f.alpha = sim::FitPowerSpectrum(pair.left.image).alpha;
  f.grid_coverage = std::count_if(cells.begin(), cells.end(), [](int c) { return c > 0; }) / 48.0;
  const cv::Mat disparity = regolith::slam::ComputeDisparity(pair.left.image, pair.right.image, {});
  const float fb = static_cast<float>(rig.fx * rig.baseline_m);
  std::vector<float> errors;
  int ground = 0;
  for (int v = 0; v < rig.height; ++v)
    for (int u = 0; u < rig.width; ++u) {
      const float z = pair.left.depth.at<float>(v, u);
      if (pair.left.semantic.at<uint8_t>(v, u) != static_cast<uint8_t>(terrain::SurfaceId::kGround) || z <= 0.0f ||
          z >= 6.0f)
        continue;
      ++ground;
      const float d = disparity.at<float>(v, u);
      if (d > 0.0f) errors.push_back(std::abs(d - fb / z));
    }
  f.sgm_valid = ground > 0 ? static_cast<double>(errors.size()) / ground : 0.0;
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    f.sgm_median_err_px = errors[errors.size() / 2];
  }
  return f;
}

int Run(const RealismArgs& a) {
  struct Pose { double x, y, yaw_deg; };
  const std::vector<Pose> poses = {{0.0, 0.0, 30.0}, {6.0, -4.0, 200.0}};
  int cases = 0, passed = 0;
  int alpha_in_range = 0;
  std::printf("%-6s %5s %5s %6s %8s %9s %13s %20s %s\n", "preset", "el", "pose", "orb", "grid_cov", "sgm_valid",
              "sgm_med_err", "power_spectrum_alpha", "pass");
  for (const std::string& preset : a.presets) {
    const terrain::Terrain t = terrain::Generate(terrain::MakePresetConfig(terrain::ParsePreset(preset), a.seed, a.size_m));
    sim::RenderConfig config;
    config.brdf = sim::ParseBrdf(a.brdf);
    config.seed = a.seed;
    config.smooth_shading = !a.flat_shading;
    if (a.ideal_optics) {
      config.sensor.mtf50_cycles_px = 0.0;
      config.sensor.vignetting = 0.0;
    }
    const sim::StereoRigConfig rig;
    const sim::StereoRenderer renderer(t, rig, config);
    for (double el : a.elevations_deg) {
      sim::Lighting sun;
      sun.sun_azimuth_rad = 135.0 * kDeg;
      sun.sun_elevation_rad = el * kDeg;
      for (size_t p = 0; p < poses.size(); ++p) {
        const Eigen::Isometry3d T = regolith::tools::BodyOnGround(t, poses[p].x, poses[p].y, poses[p].yaw_deg * kDeg);
        const Figures f = Measure(renderer.Render(T, sun, static_cast<int64_t>(p)), rig);
        const bool ok = f.orb >= 500 && f.grid_coverage >= 0.7 && f.sgm_valid >= 0.8 && f.sgm_median_err_px < 0.5;
        ++cases;
        passed += ok;
        alpha_in_range += f.alpha >= 1.6 && f.alpha <= 3.0;
        std::printf("%-6s %5.0f %5zu %6d %8.2f %9.3f %13.3f %20.2f %s\n", preset.c_str(), el, p, f.orb,
                    f.grid_coverage, f.sgm_valid, f.sgm_median_err_px, f.alpha, ok ? "yes" : "NO");
      }
    }
  }
  std::printf("realism_cases_passed: %d of %d (ORB >= 500, grid >= 0.70, SGM valid >= 0.80, median err < 0.5 px)\n",
              passed, cases);
  std::printf("power_spectrum_alpha_in_range: %d of %d (1.6 <= alpha <= 3.0 over 0.02-0.4 cycles/px)\n",
              alpha_in_range, cases);
  return 0;
}

const regolith::tools::BenchRegistrar kRealism{
    "realism", "ORB / SGM figures of rendered images vs the issue-2 targets", [](CLI::App& sub) {
      auto a = std::make_shared<RealismArgs>();
      sub.add_option("--presets", a->presets, "presets to measure")->capture_default_str();
      sub.add_option("--elevations", a->elevations_deg, "sun elevations [deg]")->capture_default_str();
      sub.add_option("--seed", a->seed, "terrain seed")->capture_default_str()->check(regolith::tools::SeedValue());
      sub.add_option("--size", a->size_m, "terrain side [m]")->capture_default_str();
      sub.add_option("--brdf", a->brdf, "lambert | oren_nayar | lommel_seeliger | hapke")->capture_default_str();
      sub.add_flag("--flat-shading", a->flat_shading, "facet normals, no micro-relief, full albedo detail (the look before issue 12)");
      sub.add_flag("--ideal-optics", a->ideal_optics, "no lens PSF, no vignetting (the sensor before issue 14)");
      return [a] { return Run(*a); };
    }};

}  // namespace
