#pragma once
// A regular height grid over the world x/y plane (x east, y north, z up).
#include <Eigen/Core>
#include <vector>

namespace regolith::terrain {

struct Heightfield {
  int nx = 0;                  ///< samples along x
  int ny = 0;                  ///< samples along y
  double resolution_m = 0.02;  ///< grid spacing [m]
  double origin_x_m = 0.0;     ///< world x of sample (0, *) [m]
  double origin_y_m = 0.0;     ///< world y of sample (*, 0) [m]
  std::vector<float> z;        ///< heights [m], row-major: z[iy * nx + ix]

  float At(int ix, int iy) const { return z[static_cast<size_t>(iy) * nx + ix]; }
  float& At(int ix, int iy) { return z[static_cast<size_t>(iy) * nx + ix]; }
  double SizeX() const { return (nx - 1) * resolution_m; }
  double SizeY() const { return (ny - 1) * resolution_m; }
  bool Contains(double x, double y) const;
  /// Chebyshev distance of world (x, y) beyond the grid's rectangle: < 0 inside, 0 on its edge [m].
  double DistanceBeyond(double x, double y) const;
  /// Bilinear height at world (x, y) [m]; clamped to the border outside the grid.
  double HeightAt(double x, double y) const;
  /// Upward unit normal from central differences at world (x, y).
  Eigen::Vector3d NormalAt(double x, double y) const;
};

}  // namespace regolith::terrain
