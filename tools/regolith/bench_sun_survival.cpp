// `regolith bench sun-survival`: how many ORB features of a view survive a change of the sun's
// azimuth at the same pose (issue 12). Per preset x sun elevation x pose, the left image is
// rendered at the base azimuth (frame 0) and at base + change (frame 1, so the sensor noise
// differs as between two real frames); a keypoint survives when it has a mutual best match,
// Hamming <= 50, among the other view's keypoints within 3 px (same pose: same pixel). Change 0
// is the noise-only baseline. Real ground loses features smoothly as the sun turns; grid-aligned
// shading artefacts survive or vanish with the grid instead.
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/render/renderer.h"
#include "terrain/terrain.h"
#include "tools/regolith/bench.h"
#include "tools/regolith/render_io.h"

namespace {

namespace sim = regolith::sim;
namespace terrain = regolith::terrain;
constexpr double kDeg = M_PI / 180.0;
constexpr int kMaxHamming = 50;
constexpr float kRadiusPx = 3.0f;

struct SurvivalArgs {
  std::vector<std::string> presets = {"lunar"};
  std::vector<double> elevations_deg = {8, 30};
  std::vector<double> changes_deg = {0, 30, 90, 180};
  double base_azimuth_deg = 135.0;
  uint64_t seed = 5;
  double size_m = 40.0;
  int features = 2000;
  bool flat_shading = false;
};

struct Features {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};

Features Detect(const cv::Mat& image, int n) {
  Features f;
  cv::ORB::create(n)->detectAndCompute(image, cv::noArray(), f.keypoints, f.descriptors);
  return f;
}

/// For each keypoint of a: the index of its best match (Hamming) among b's keypoints within
/// kRadiusPx, or -1.
std::vector<int> BestWithinRadius(const Features& a, const Features& b) {
  std::vector<int> best(a.keypoints.size(), -1);
  for (size_t i = 0; i < a.keypoints.size(); ++i) {
    int best_d = 1 << 30;
    for (size_t j = 0; j < b.keypoints.size(); ++j) {
      const cv::Point2f d = a.keypoints[i].pt - b.keypoints[j].pt;
      if (d.dot(d) > kRadiusPx * kRadiusPx) continue;
      const int h = static_cast<int>(cv::norm(a.descriptors.row(static_cast<int>(i)),
                                              b.descriptors.row(static_cast<int>(j)), cv::NORM_HAMMING));
      if (h < best_d) {
        best_d = h;
        best[i] = static_cast<int>(j);
      }
    }
    if (best_d > kMaxHamming) best[i] = -1;
  }
  return best;
}

/// Fraction of a's keypoints with a mutual best match (within kRadiusPx, Hamming <= 50) in b.
double Survival(const Features& a, const Features& b) {
  if (a.keypoints.empty()) return 0.0;
  const std::vector<int> ab = BestWithinRadius(a, b), ba = BestWithinRadius(b, a);
  int mutual = 0;
  for (size_t i = 0; i < ab.size(); ++i) mutual += ab[i] >= 0 && ba[ab[i]] == static_cast<int>(i);
  return static_cast<double>(mutual) / a.keypoints.size();
}

sim::Lighting Sun(double azimuth_deg, double elevation_deg) {
  sim::Lighting sun;
  sun.sun_azimuth_rad = std::fmod(azimuth_deg, 360.0) * kDeg;
  sun.sun_elevation_rad = elevation_deg * kDeg;
  return sun;
}

int Run(const SurvivalArgs& a) {
  struct Pose { double x, y, yaw_deg; };
  // The lunar low-sun view of issue 12 first, then the two poses of `bench realism`.
  const std::vector<Pose> poses = {{1.0, 2.0, 60.0}, {0.0, 0.0, 30.0}, {6.0, -4.0, 200.0}};
  std::map<double, std::pair<double, int>> mean_by_change;  // change -> (sum, count)
  std::printf("%-6s %5s %5s %6s %8s %9s\n", "preset", "el", "pose", "orb", "change", "survival");
  for (const std::string& preset : a.presets) {
    const terrain::Terrain t = terrain::Generate(terrain::MakePresetConfig(terrain::ParsePreset(preset), a.seed, a.size_m));
    sim::RenderConfig config;
    config.seed = a.seed;
    config.smooth_shading = !a.flat_shading;
    const sim::StereoRigConfig rig;
    const sim::StereoRenderer renderer(t, rig, config);
    for (double el : a.elevations_deg) {
      for (size_t p = 0; p < poses.size(); ++p) {
        const Eigen::Isometry3d T_world_body =
            regolith::tools::BodyOnGround(t, poses[p].x, poses[p].y, poses[p].yaw_deg * kDeg);
        const Eigen::Isometry3d T_world_left = T_world_body * rig.T_body_left();
        const Features base = Detect(renderer.RenderView(T_world_left, Sun(a.base_azimuth_deg, el), 0).image, a.features);
        for (double change : a.changes_deg) {
          const sim::RenderedView other = renderer.RenderView(T_world_left, Sun(a.base_azimuth_deg + change, el), 1);
          const double s = Survival(base, Detect(other.image, a.features));
          mean_by_change[change].first += s;
          ++mean_by_change[change].second;
          std::printf("%-6s %5.0f %5zu %6zu %8.0f %9.3f\n", preset.c_str(), el, p, base.keypoints.size(), change, s);
        }
      }
    }
  }
  for (const auto& [change, sum_count] : mean_by_change)
    std::printf("sun_survival_mean_change_%.0f_deg: %.3f\n", change, sum_count.first / sum_count.second);
  return 0;
}

const regolith::tools::BenchRegistrar kSunSurvival{
    "sun-survival", "Fraction of ORB features surviving a sun-azimuth change at the same pose", [](CLI::App& sub) {
      auto a = std::make_shared<SurvivalArgs>();
      sub.add_option("--presets", a->presets, "presets to measure")->capture_default_str();
      sub.add_option("--elevations", a->elevations_deg, "sun elevations [deg]")->capture_default_str();
      sub.add_option("--changes", a->changes_deg, "sun-azimuth changes [deg]")->capture_default_str();
      sub.add_option("--base-azimuth", a->base_azimuth_deg, "azimuth of the reference view [deg]")->capture_default_str();
      sub.add_option("--seed", a->seed, "terrain and sensor seed")->capture_default_str();
      sub.add_option("--size", a->size_m, "terrain side [m]")->capture_default_str();
      sub.add_flag("--flat-shading", a->flat_shading, "facet normals, no micro-relief, full albedo detail (the look before issue 12)");
      sub.add_option("--features", a->features, "ORB features per image")->capture_default_str()->check(CLI::Range(1, 100000));
      return [a] { return Run(*a); };
    }};

}  // namespace
