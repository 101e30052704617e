#include "terrain/craters.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "terrain/far_field.h"
#include "terrain/random.h"

namespace regolith::terrain {

double CraterProfile(double x, double depth_ratio, double rim_ratio) {
  x = std::abs(x);
  if (x <= 1.0) return rim_ratio - depth_ratio * (1.0 - x * x);
  if (x >= kEjectaExtentRadii) return 0.0;
  // x^-3 falloff shifted so the blanket ends continuously at the cut-off radius.
  const double tail = 1.0 / (kEjectaExtentRadii * kEjectaExtentRadii * kEjectaExtentRadii);
  return rim_ratio * (1.0 / (x * x * x) - tail) / (1.0 - tail);
}

double ExpectedCraterCount(const CraterConfig& config, double area_m2, double d) {
  d = std::max(d, config.min_diameter_m);
  if (d >= config.max_diameter_m) return 0.0;
  return area_m2 * config.sfd_c *
         (std::pow(d, -config.sfd_b) - std::pow(config.max_diameter_m, -config.sfd_b));
}

std::vector<Crater> SampleCraters(const CraterConfig& config, double x0, double y0, double x1,
                                  double y1, uint64_t seed) {
  std::vector<Crater> craters;
  if (!config.enabled) return craters;
  const double area = (x1 - x0) * (y1 - y0);
  Rng count_rng(seed, "craters.count");
  const int64_t n = count_rng.Poisson(ExpectedCraterCount(config, area, config.min_diameter_m));
  craters.reserve(n);
  const double b = config.sfd_b;
  const double lo = std::pow(config.min_diameter_m, -b), hi = std::pow(config.max_diameter_m, -b);
  for (int64_t i = 0; i < n; ++i) {
    Rng rng(seed, "craters", static_cast<uint64_t>(i));
    Crater crater;
    // Inverse CDF of the truncated power law: N(>D) ∝ D^-b - Dmax^-b.
    crater.diameter_m = std::pow(lo - rng.Uniform() * (lo - hi), -1.0 / b);
    crater.center = Eigen::Vector2d(rng.Uniform(x0, x1), rng.Uniform(y0, y1));
    crater.freshness = rng.Uniform(config.freshness_min, 1.0);
    craters.push_back(crater);
  }
  return craters;
}

namespace {

struct Footprint {
  int ix0, ix1, iy0, iy1;
};

Footprint FootprintOf(const Crater& crater, const Heightfield& h) {
  const double reach = kEjectaExtentRadii * 0.5 * crater.diameter_m;
  const auto to_index = [&](double v, double origin, int n, bool up) {
    const double u = (v - origin) / h.resolution_m;
    return std::clamp(static_cast<int>(up ? std::ceil(u) : std::floor(u)), 0, n - 1);
  };
  return {to_index(crater.center.x() - reach, h.origin_x_m, h.nx, false),
          to_index(crater.center.x() + reach, h.origin_x_m, h.nx, true),
          to_index(crater.center.y() - reach, h.origin_y_m, h.ny, false),
          to_index(crater.center.y() + reach, h.origin_y_m, h.ny, true)};
}

}  // namespace

void ApplyCraters(const std::vector<Crater>& craters, const CraterConfig& config, Heightfield* height) {
  Heightfield& h = *height;
  std::vector<Footprint> footprints;
  footprints.reserve(craters.size());
  for (const Crater& c : craters) footprints.push_back(FootprintOf(c, h));
  const int block = 32;
  const int blocks = (h.ny + block - 1) / block;
  tbb::parallel_for(0, blocks, [&](int b) {
    const int row0 = b * block, row1 = std::min(h.ny, row0 + block) - 1;
    for (size_t k = 0; k < craters.size(); ++k) {
      const Footprint& f = footprints[k];
      if (f.iy1 < row0 || f.iy0 > row1) continue;
      const Crater& c = craters[k];
      const double radius = 0.5 * c.diameter_m, scale = c.freshness * c.diameter_m;
      for (int iy = std::max(row0, f.iy0); iy <= std::min(row1, f.iy1); ++iy) {
        const double dy = h.origin_y_m + iy * h.resolution_m - c.center.y();
        for (int ix = f.ix0; ix <= f.ix1; ++ix) {
          const double dx = h.origin_x_m + ix * h.resolution_m - c.center.x();
          const double x = std::sqrt(dx * dx + dy * dy) / radius;
          if (x >= kEjectaExtentRadii) continue;
          h.At(ix, iy) += static_cast<float>(scale * CraterProfile(x, config.depth_ratio, config.rim_ratio));
        }
      }
    }
  });
}

void ApplyCratersToFarField(const std::vector<Crater>& tile_craters, const CraterConfig& config,
                            const Heightfield& tile, double growth, uint64_t seed, Mesh* ring) {
  if (!config.enabled || ring->vertices.empty()) return;
  const double half = 0.5 * tile.SizeX(), cx = tile.origin_x_m + half, cy = tile.origin_y_m + half;
  const double cell_per_m = growth - 1.0;  // a ring cell is about (growth - 1) · its half-extent
  std::vector<Crater> craters;
  for (const Crater& c : tile_craters)  // those whose ejecta reach past the tile's edge
    if (tile.DistanceBeyond(c.center.x(), c.center.y()) > -kEjectaExtentRadii * 0.5 * c.diameter_m) craters.push_back(c);
  // The ring's own, out to where even the largest crater spans fewer than four cells.
  CraterConfig own = config;
  own.min_diameter_m = std::max(config.min_diameter_m, 4.0 * cell_per_m * half);
  if (own.min_diameter_m < own.max_diameter_m) {
    double reach_half = config.max_diameter_m / (4.0 * cell_per_m) + kEjectaExtentRadii * 0.5 * config.max_diameter_m;
    double extent = 0.0;
    for (const Eigen::Vector3f& p : ring->vertices) extent = std::max(extent, tile.DistanceBeyond(p.x(), p.y()) + half);
    reach_half = std::min(std::max(reach_half, half), extent);
    for (const Crater& c : SampleCraters(own, cx - reach_half, cy - reach_half, cx + reach_half, cy + reach_half,
                                         noise::Mix64(seed ^ StreamId("far_field.craters")))) {
      const double beyond = tile.DistanceBeyond(c.center.x(), c.center.y());
      const double resolved = 4.0 * cell_per_m * (beyond + half);
      if (beyond > kEjectaExtentRadii * 0.5 * c.diameter_m && c.diameter_m >= resolved) craters.push_back(c);
    }
  }
  tbb::parallel_for(FarFieldBorderVertices(tile), ring->vertices.size(), [&](size_t v) {
    Eigen::Vector3f& p = ring->vertices[v];
    double dz = 0.0;
    for (const Crater& c : craters) {  // in list order: the sum does not depend on anything else
      const double radius = 0.5 * c.diameter_m, dx = p.x() - c.center.x(), dy = p.y() - c.center.y();
      const double reach = kEjectaExtentRadii * radius;
      if (std::abs(dx) >= reach || std::abs(dy) >= reach) continue;
      const double x = std::sqrt(dx * dx + dy * dy) / radius;
      if (x < kEjectaExtentRadii)
        dz += c.freshness * c.diameter_m * CraterProfile(x, config.depth_ratio, config.rim_ratio);
    }
    p.z() += static_cast<float>(dz);
  });
}

}  // namespace regolith::terrain
