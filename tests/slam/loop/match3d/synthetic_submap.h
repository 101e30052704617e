#pragma once
// Test helper: synthetic submap clouds for the 3D matcher. A gently undulating ground with
// half-ellipsoid rocks (a 2.5-D height field sampled on a grid), grey texture as colour, and
// stereo-like noise (along the ray from a mast camera, σ growing with range²).
#include <cmath>
#include <random>

#include "slam/frontend/stereo_depth.h"

namespace regolith::slam::testing {

struct Rock {
  double x, y, rx, ry, h;
};

inline double SceneHeight(double x, double y, const std::vector<Rock>& rocks, double phase) {
  double z = 0.04 * std::sin(1.3 * x + phase) * std::cos(0.9 * y - phase);
  for (const auto& r : rocks) {
    const double u = (x - r.x) / r.rx, v = (y - r.y) / r.ry, q = 1.0 - u * u - v * v;
    if (q > 0.0) z = std::max(z, r.h * std::sqrt(q));
  }
  return z;
}

/// A rocky patch of side `size_m` centred at the origin, sampled every `step_m` [m].
inline Cloud::Ptr RockyScene(unsigned seed, double size_m = 6.0, double step_m = 0.025, int rocks_n = 18) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-size_m / 2 + 0.3, size_m / 2 - 0.3), rad(0.12, 0.45), hgt(0.5, 1.0);
  std::vector<Rock> rocks;
  for (int i = 0; i < rocks_n; ++i) {
    const double rx = rad(rng), ry = rad(rng);
    rocks.push_back({pos(rng), pos(rng), rx, ry, hgt(rng) * std::min(rx, ry)});
  }
  const double phase = std::uniform_real_distribution<double>(0, 6.28)(rng);
  Cloud::Ptr cloud(new Cloud);
  const int n = static_cast<int>(size_m / step_m);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double x = -size_m / 2 + i * step_m, y = -size_m / 2 + j * step_m;
      pcl::PointXYZRGB p;
      p.x = static_cast<float>(x), p.y = static_cast<float>(y);
      p.z = static_cast<float>(SceneHeight(x, y, rocks, phase));
      const double grey = 120 + 50 * std::sin(3.1 * x + phase) * std::cos(2.3 * y) + 200 * (p.z - 0.04) +
                          15 * std::sin(17.0 * x * y);
      p.r = p.g = p.b = static_cast<uint8_t>(std::clamp(grey, 0.0, 255.0));
      cloud->push_back(p);
    }
  }
  return cloud;
}

/// T·cloud with noise along the ray from (0, 0, 1) of σ = k·range² (stereo: σ_z ∝ z²) [m].
inline Cloud::Ptr MovedNoisy(const Cloud& cloud, const Eigen::Isometry3d& T, double k, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  Cloud::Ptr out(new Cloud);
  const Eigen::Vector3d eye(0, 0, 1);
  for (const auto& p : cloud.points) {
    Eigen::Vector3d v = p.getVector3fMap().cast<double>();
    const Eigen::Vector3d ray = v - eye;
    v += ray.normalized() * (k * ray.squaredNorm() * n01(rng));
    pcl::PointXYZRGB q = p;
    q.getVector3fMap() = (T * v).cast<float>();
    out->push_back(q);
  }
  return out;
}

/// A flat, uniformly grey square: no curvature and no texture anywhere.
inline Cloud::Ptr FlatScene(double size_m = 4.0, double step_m = 0.025) {
  Cloud::Ptr cloud(new Cloud);
  const int n = static_cast<int>(size_m / step_m);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      pcl::PointXYZRGB p;
      p.x = static_cast<float>(-size_m / 2 + i * step_m), p.y = static_cast<float>(-size_m / 2 + j * step_m), p.z = 0;
      p.r = p.g = p.b = 128;
      cloud->push_back(p);
    }
  return cloud;
}

}  // namespace regolith::slam::testing
