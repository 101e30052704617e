#pragma once
// Hashed lattice noise (own implementation, no tables): 2D/3D gradient noise (Perlin 2002,
// quintic fade), 2D value noise, and fBm sums. Header-inline because the albedo field evaluates
// it once per rendered pixel; every function is a pure function of (seed, position).
#include <cmath>
#include <cstdint>


namespace regolith::terrain::noise {

/// SplitMix64 finaliser: a well-mixed 64-bit hash (Steele et al. 2014).
inline uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Cheap 32-bit hash of an integer lattice point and a seed (for per-pixel noise).
inline uint32_t HashCell(int32_t ix, int32_t iy, uint32_t seed) {
  uint32_t h = seed ^ (static_cast<uint32_t>(ix) * 0x8da6b343u) ^ (static_cast<uint32_t>(iy) * 0xd8163841u);
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

inline uint32_t HashCell3(int32_t ix, int32_t iy, int32_t iz, uint32_t seed) {
  return HashCell(ix, iy, seed ^ (static_cast<uint32_t>(iz) * 0xcb1ab31fu));
}

/// Maps a hash to [0, 1).
inline float ToUnit(uint32_t h) { return static_cast<float>(h >> 8) * (1.0f / 16777216.0f); }

inline float Fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
inline float Lerp(float a, float b, float t) { return a + t * (b - a); }

/// Dot product of the hashed lattice gradient (one of the 4 diagonals (±1, ±1)) with the offset;
/// sign flips rather than a table or switch, so the SIMD version below is bit-identical.
inline float Grad2(uint32_t h, float dx, float dy) {
  return ((h & 1u) ? -dx : dx) + ((h & 2u) ? -dy : dy);
}

/// 2D gradient noise, zero at lattice points, roughly in [-1, 1].
inline float Gradient2(float x, float y, uint32_t seed) {
  const float fx0 = std::floor(x), fy0 = std::floor(y);
  const int32_t ix = static_cast<int32_t>(fx0), iy = static_cast<int32_t>(fy0);
  const float dx = x - fx0, dy = y - fy0;
  const float n00 = Grad2(HashCell(ix, iy, seed), dx, dy);
  const float n10 = Grad2(HashCell(ix + 1, iy, seed), dx - 1.0f, dy);
  const float n01 = Grad2(HashCell(ix, iy + 1, seed), dx, dy - 1.0f);
  const float n11 = Grad2(HashCell(ix + 1, iy + 1, seed), dx - 1.0f, dy - 1.0f);
  const float u = Fade(dx), v = Fade(dy);
  return Lerp(Lerp(n00, n10, u), Lerp(n01, n11, u), v);
}

/// 2D value noise in [-1, 1] (smoothstep interpolation of hashed lattice values).
inline float Value2(float x, float y, uint32_t seed) {
  const float fx0 = std::floor(x), fy0 = std::floor(y);
  const int32_t ix = static_cast<int32_t>(fx0), iy = static_cast<int32_t>(fy0);
  const float dx = x - fx0, dy = y - fy0;
  const float u = dx * dx * (3.0f - 2.0f * dx), v = dy * dy * (3.0f - 2.0f * dy);
  const float a = ToUnit(HashCell(ix, iy, seed)), b = ToUnit(HashCell(ix + 1, iy, seed));
  const float c = ToUnit(HashCell(ix, iy + 1, seed)), d = ToUnit(HashCell(ix + 1, iy + 1, seed));
  return 2.0f * Lerp(Lerp(a, b, u), Lerp(c, d, u), v) - 1.0f;
}

/// 3D gradient noise (12 edge gradients of the cube), roughly in [-1, 1]; used for rock shapes.
float Gradient3(float x, float y, float z, uint32_t seed);

/// fBm of 2D gradient noise: sum_i gain^i · Gradient2(p · 2^i / wavelength), octave i reseeded.
inline float Fbm2(float x, float y, float wavelength, int octaves, float gain, uint32_t seed) {
  float sum = 0.0f, amplitude = 1.0f, frequency = 1.0f / wavelength;
  for (int i = 0; i < octaves; ++i) {
    // A per-octave offset keeps the lattices of successive octaves from sharing the origin.
    const float offset = 17.31f * static_cast<float>(i);
    sum += amplitude * Gradient2(x * frequency + offset, y * frequency - offset,
                                 seed + 0x9e37u * static_cast<uint32_t>(i));
    amplitude *= gain;
    frequency *= 2.0f;
  }
  return sum;
}

/// Standard deviation of one octave of Gradient2 (estimated once, deterministically).
float Gradient2StdDev();

}  // namespace regolith::terrain::noise
