#include "terrain/rocks.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

#include "terrain/random.h"

namespace regolith::terrain {

double GolombekQ(double k, bool lunar) { return lunar ? 0.5648 + 0.01285 / k : 1.79 + 0.152 / k; }

double GolombekCumulativeArea(const RockConfig& config, double d) {
  return config.k * std::exp(-GolombekQ(config.k, config.lunar_q) * d);
}

GolombekSampler::GolombekSampler(const RockConfig& config) {
  // n(D) = -dF/dD / (π D²/4) = k q e^{-qD} / (π D²/4); integrated in ln D (dD = D dlnD) with the
  // trapezoid rule on 4096 log-spaced nodes: relative error far below the sampling noise.
  const double q = GolombekQ(config.k, config.lunar_q);
  const auto density_dlnd = [&](double d) {
    return config.k * q * std::exp(-q * d) / (M_PI * d * d / 4.0) * d;
  };
  const int nodes = 4096;
  const double l0 = std::log(config.min_diameter_m), l1 = std::log(config.max_diameter_m);
  log_d_.resize(nodes);
  count_below_.assign(nodes, 0.0);
  for (int i = 0; i < nodes; ++i) log_d_[i] = l0 + (l1 - l0) * i / (nodes - 1);
  for (int i = 1; i < nodes; ++i) {
    const double step = log_d_[i] - log_d_[i - 1];
    count_below_[i] = count_below_[i - 1] + 0.5 * step *
                      (density_dlnd(std::exp(log_d_[i - 1])) + density_dlnd(std::exp(log_d_[i])));
  }
}

double GolombekSampler::CountAbove(double d) const {
  const double l = std::log(d);
  if (l <= log_d_.front()) return count_below_.back();
  if (l >= log_d_.back()) return 0.0;
  const size_t i = std::upper_bound(log_d_.begin(), log_d_.end(), l) - log_d_.begin();
  const double t = (l - log_d_[i - 1]) / (log_d_[i] - log_d_[i - 1]);
  return count_below_.back() - (count_below_[i - 1] + t * (count_below_[i] - count_below_[i - 1]));
}

double GolombekSampler::Sample(double u) const {
  const double target = u * count_below_.back();
  size_t i = std::upper_bound(count_below_.begin(), count_below_.end(), target) - count_below_.begin();
  i = std::clamp<size_t>(i, 1, count_below_.size() - 1);
  const double span = count_below_[i] - count_below_[i - 1];
  const double t = span > 0.0 ? (target - count_below_[i - 1]) / span : 0.0;
  return std::exp(log_d_[i - 1] + t * (log_d_[i] - log_d_[i - 1]));
}

double ExpectedRockCount(const RockConfig& config, double area_m2, double d) {
  return area_m2 * GolombekSampler(config).CountAbove(d);
}

namespace {

float PrototypeHeight(const Mesh& mesh) {
  float top = 0.0f;
  for (const auto& v : mesh.vertices) top = std::max(top, v.z());
  return top;
}

/// Lowest ground under a footprint: its centre and 8 points on a circle of `radius` [m].
double LowestGroundUnder(const std::function<double(double, double)>& ground, double x, double y, double radius) {
  double lowest = ground(x, y);
  for (int i = 0; i < 8; ++i) {
    const double a = i * M_PI / 4.0;
    lowest = std::min(lowest, ground(x + radius * std::cos(a), y + radius * std::sin(a)));
  }
  return lowest;
}

}  // namespace

RockInstance ShapeRock(const RockConfig& config, const std::vector<Mesh>& prototypes, double diameter_m,
                       double radius_m, double x, double y, const std::function<double(double, double)>& ground,
                       Rng& rng) {
  RockInstance rock;
  rock.diameter_m = diameter_m;
  const bool two_levels = prototypes.size() == 2 * static_cast<size_t>(config.prototypes);
  const size_t shapes = two_levels ? config.prototypes : prototypes.size();
  rock.prototype = static_cast<int>(rng.Next() % shapes);
  if (two_levels && rock.diameter_m >= config.detailed_diameter_m) rock.prototype += config.prototypes;
  const double z_scale = std::exp(0.2 * rng.Normal());  // height variety between instances
  const double rock_height = PrototypeHeight(prototypes[rock.prototype]) * rock.diameter_m * z_scale;
  const double base = LowestGroundUnder(ground, x, y, radius_m) - config.burial * rock_height;
  const double yaw = rng.Uniform(0.0, 2.0 * M_PI);
  const double tilt = rng.Uniform(0.0, config.max_tilt_rad), tilt_axis = rng.Uniform(0.0, 2.0 * M_PI);
  const Eigen::Vector3f axis(std::cos(tilt_axis), std::sin(tilt_axis), 0.0f);
  rock.T_world_rock = Eigen::Translation3f(x, y, base) * Eigen::AngleAxisf(tilt, axis) *
                      Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) *
                      Eigen::Scaling(Eigen::Vector3f(rock.diameter_m, rock.diameter_m, rock.diameter_m * z_scale));
  rock.center_world = Eigen::Vector3d(x, y, ground(x, y));
  const double albedo = config.albedo_mean + config.albedo_spread * rng.Normal();
  rock.albedo = static_cast<float>(std::clamp(albedo, 0.02, 0.9));
  return rock;
}

std::vector<RockInstance> PlaceRocks(const RockConfig& config, const Heightfield& height,
                                     const std::vector<Mesh>& prototypes, uint64_t seed) {
  std::vector<RockInstance> rocks;
  if (!config.enabled || prototypes.empty()) return rocks;
  const GolombekSampler sampler(config);
  const double area = height.SizeX() * height.SizeY();
  const int64_t n = Rng(seed, "rocks.count").Poisson(area * sampler.CountAbove(config.min_diameter_m));
  const auto ground = [&height](double x, double y) { return height.HeightAt(x, y); };
  rocks.reserve(n);
  for (int64_t i = 0; i < n; ++i) {
    Rng rng(seed, "rocks", static_cast<uint64_t>(i));
    const double diameter = sampler.Sample(rng.Uniform());
    const double r = std::min(0.5 * diameter, 0.25 * std::min(height.SizeX(), height.SizeY()));
    const double x = height.origin_x_m + rng.Uniform(r, height.SizeX() - r);
    const double y = height.origin_y_m + rng.Uniform(r, height.SizeY() - r);
    rocks.push_back(ShapeRock(config, prototypes, diameter, r, x, y, ground, rng));
  }
  return rocks;
}

}  // namespace regolith::terrain
