#include "terrain/heightfield.h"

#include <algorithm>
#include <cmath>

namespace regolith::terrain {

bool Heightfield::Contains(double x, double y) const {
  const double u = (x - origin_x_m) / resolution_m, v = (y - origin_y_m) / resolution_m;
  return u >= 0.0 && v >= 0.0 && u <= nx - 1 && v <= ny - 1;
}

double Heightfield::DistanceBeyond(double x, double y) const {
  const double hx = 0.5 * SizeX(), hy = 0.5 * SizeY();
  return std::max(std::abs(x - (origin_x_m + hx)) - hx, std::abs(y - (origin_y_m + hy)) - hy);
}

double Heightfield::HeightAt(double x, double y) const {
  const double u = std::clamp((x - origin_x_m) / resolution_m, 0.0, nx - 1.0);
  const double v = std::clamp((y - origin_y_m) / resolution_m, 0.0, ny - 1.0);
  const int ix = std::min(static_cast<int>(u), nx - 2);
  const int iy = std::min(static_cast<int>(v), ny - 2);
  const double fx = u - ix, fy = v - iy;
  const double z00 = At(ix, iy), z10 = At(ix + 1, iy), z01 = At(ix, iy + 1), z11 = At(ix + 1, iy + 1);
  return (1 - fy) * ((1 - fx) * z00 + fx * z10) + fy * ((1 - fx) * z01 + fx * z11);
}

Eigen::Vector3d Heightfield::NormalAt(double x, double y) const {
  const double h = resolution_m;
  const double dzdx = (HeightAt(x + h, y) - HeightAt(x - h, y)) / (2 * h);
  const double dzdy = (HeightAt(x, y + h) - HeightAt(x, y - h)) / (2 * h);
  return Eigen::Vector3d(-dzdx, -dzdy, 1.0).normalized();
}

}  // namespace regolith::terrain
