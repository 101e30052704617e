#include "terrain/far_field_rocks.h"

#include <algorithm>
#include <cmath>

#include "terrain/random.h"
#include "terrain/rocks.h"

namespace regolith::terrain {

MeshHeightQuery::MeshHeightQuery(const Mesh& mesh, double x0, double y0, double x1, double y1, double cell_m)
    : mesh_(&mesh), x0_(x0), y0_(y0), inv_cell_(1.0 / cell_m),
      nx_(std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell_m)))),
      ny_(std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell_m)))),
      buckets_(static_cast<size_t>(nx_) * ny_) {
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& p = mesh.vertices[tri[k]];
      lo_x = std::min(lo_x, static_cast<double>(p.x())), hi_x = std::max(hi_x, static_cast<double>(p.x()));
      lo_y = std::min(lo_y, static_cast<double>(p.y())), hi_y = std::max(hi_y, static_cast<double>(p.y()));
    }
    const int i0 = static_cast<int>(std::floor((lo_x - x0_) * inv_cell_)), i1 = static_cast<int>(std::floor((hi_x - x0_) * inv_cell_));
    const int j0 = static_cast<int>(std::floor((lo_y - y0_) * inv_cell_)), j1 = static_cast<int>(std::floor((hi_y - y0_) * inv_cell_));
    if (i1 < 0 || j1 < 0 || i0 >= nx_ || j0 >= ny_) continue;
    for (int j = std::max(j0, 0); j <= std::min(j1, ny_ - 1); ++j)
      for (int i = std::max(i0, 0); i <= std::min(i1, nx_ - 1); ++i)
        buckets_[static_cast<size_t>(j) * nx_ + i].push_back(static_cast<int>(t));
  }
}

std::optional<double> MeshHeightQuery::HeightAt(double x, double y) const {
  const int i = static_cast<int>(std::floor((x - x0_) * inv_cell_)), j = static_cast<int>(std::floor((y - y0_) * inv_cell_));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return std::nullopt;
  for (int t : buckets_[static_cast<size_t>(j) * nx_ + i]) {
    const auto& tri = mesh_->triangles[t];
    const Eigen::Vector3d a = mesh_->vertices[tri[0]].cast<double>(), b = mesh_->vertices[tri[1]].cast<double>(),
                          c = mesh_->vertices[tri[2]].cast<double>();
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (det == 0.0) continue;
    const double u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
    const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
    constexpr double kEps = 1e-9;  // a point on a shared edge belongs to either triangle
    if (u >= -kEps && v >= -kEps && u + v <= 1.0 + kEps) return (1.0 - u - v) * a.z() + u * b.z() + v * c.z();
  }
  return std::nullopt;
}

namespace {

/// Bands beyond the tile's edge, [lo_m, hi_m), each doubling the last: [0, 1), [1, 2), [2, 4), ...
struct Band {
  double lo_m, hi_m;
};

std::vector<Band> Bands(double band_m) {
  std::vector<Band> bands;
  for (double lo = 0.0, hi = 1.0; lo < band_m; lo = hi, hi *= 2.0) bands.push_back({lo, std::min(hi, band_m)});
  return bands;
}

}  // namespace

std::vector<RockInstance> PlaceFarFieldRocks(const RockConfig& rocks, const FarFieldConfig& config,
                                             const Heightfield& tile, const Mesh& ring,
                                             const std::vector<Mesh>& prototypes, uint64_t seed) {
  std::vector<RockInstance> out;
  if (!rocks.enabled || prototypes.empty() || ring.triangles.empty() || config.rock_band_m <= 0.0) return out;
  const double half_x = 0.5 * tile.SizeX(), half_y = 0.5 * tile.SizeY();
  const double cx = tile.origin_x_m + half_x, cy = tile.origin_y_m + half_y;
  const double reach = config.rock_band_m + rocks.max_diameter_m;  // footprints reach past the band
  const MeshHeightQuery ring_height(ring, cx - half_x - reach, cy - half_y - reach, cx + half_x + reach,
                                    cy + half_y + reach, 1.0);
  bool outside_ring = false;
  const auto ground = [&](double x, double y) {
    if (tile.DistanceBeyond(x, y) <= 0.0) return tile.HeightAt(x, y);
    const std::optional<double> z = ring_height.HeightAt(x, y);
    outside_ring |= !z.has_value();
    return z.value_or(0.0);
  };
  const GolombekSampler sampler(rocks);
  const double total = sampler.CountAbove(rocks.min_diameter_m);
  const std::vector<Band> bands = Bands(config.rock_band_m);
  for (size_t b = 0; b < bands.size(); ++b) {
    const Band& band = bands[b];
    const double d_min = std::max(rocks.min_diameter_m, config.rock_min_diameter_per_m * band.lo_m);
    if (d_min >= rocks.max_diameter_m) break;
    const double above = sampler.CountAbove(d_min);
    const double area = 4.0 * ((half_x + band.hi_m) * (half_y + band.hi_m) - (half_x + band.lo_m) * (half_y + band.lo_m));
    const int64_t n = Rng(seed, "far_field.rocks.count", b).Poisson(area * above);
    for (int64_t i = 0; i < n; ++i) {
      Rng rng(seed, "far_field.rocks", (static_cast<uint64_t>(b) << 40) + static_cast<uint64_t>(i));
      // Size conditional on >= d_min: the upper part of the cumulative count.
      const double diameter = sampler.Sample(1.0 - (1.0 - rng.Uniform()) * above / total);
      double x = 0.0, y = 0.0, beyond = -1.0;
      while (!(beyond >= band.lo_m && beyond < band.hi_m)) {  // uniform over the band's square frame
        x = rng.Uniform(cx - half_x - band.hi_m, cx + half_x + band.hi_m);
        y = rng.Uniform(cy - half_y - band.hi_m, cy + half_y + band.hi_m);
        beyond = tile.DistanceBeyond(x, y);
      }
      if (beyond <= 0.0) continue;  // the tile's own rocks cover the tile
      outside_ring = false;
      RockInstance rock = ShapeRock(rocks, prototypes, diameter, 0.5 * diameter, x, y, ground, rng);
      if (!outside_ring) out.push_back(rock);
    }
  }
  return out;
}

}  // namespace regolith::terrain
