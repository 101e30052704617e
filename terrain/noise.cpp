#include "terrain/noise.h"

namespace regolith::terrain::noise {
namespace {

// Perlin's 12 cube-edge gradients (Perlin 2002, "Improving Noise").
float Grad3(uint32_t h, float x, float y, float z) {
  switch (h % 12u) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    default: return -y - z;
  }
}

}  // namespace

float Gradient3(float x, float y, float z, uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const int32_t ix = static_cast<int32_t>(fx), iy = static_cast<int32_t>(fy), iz = static_cast<int32_t>(fz);
  const float dx = x - fx, dy = y - fy, dz = z - fz;
  const float u = Fade(dx), v = Fade(dy), w = Fade(dz);
  float corner[2][2][2];
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        corner[k][j][i] = Grad3(HashCell3(ix + i, iy + j, iz + k, seed), dx - i, dy - j, dz - k);
  const float y0 = Lerp(Lerp(corner[0][0][0], corner[0][0][1], u), Lerp(corner[0][1][0], corner[0][1][1], u), v);
  const float y1 = Lerp(Lerp(corner[1][0][0], corner[1][0][1], u), Lerp(corner[1][1][0], corner[1][1][1], u), v);
  return Lerp(y0, y1, w);
}

float Gradient2StdDev() {
  // Sampled on a fixed irrational-step grid over many lattice cells: deterministic and accurate
  // to well below a percent, computed once.
  static const float stddev = [] {
    double sum = 0.0, sum2 = 0.0;
    const int n = 256;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double v = Gradient2(i * 0.618034f + 0.1f, j * 0.7548777f + 0.2f, 12345u);
        sum += v;
        sum2 += v * v;
      }
    const double mean = sum / (n * n);
    return static_cast<float>(std::sqrt(sum2 / (n * n) - mean * mean));
  }();
  return stddev;
}

}  // namespace regolith::terrain::noise
