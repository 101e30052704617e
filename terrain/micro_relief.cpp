// Analytic slope of the sub-grid fBm octaves. One octave is noise::Gradient2 at
// (x·f + o, y·f − o): with corner gradients g_ij, offsets n_ij = g_ij · (dx − i, dy − j) and the
// quintic fade u = F(dx), v = F(dy), the noise is n = a + v (b − a) with a = lerp(n00, n10, u),
// b = lerp(n01, n11, u), so
//   ∂n/∂dx = a_x + v (b_x − a_x),          a_x = lerp(g00x, g10x, u) + F'(dx) (n10 − n00), b_x alike,
//   ∂n/∂dy = a_y + v (b_y − a_y) + F'(dy) (b − a),   a_y = lerp(g00y, g10y, u), b_y alike,
// and ∂z/∂x = scale · amplitude · f · ∂n/∂dx (∂z/∂y alike), F'(t) = 30 t² (t − 1)².
#include "terrain/micro_relief.h"

#include <algorithm>
#include <cmath>

#include "terrain/noise.h"
#include "terrain/noise_simd.h"
#include "terrain/random.h"
#include "terrain/terrain.h"

namespace regolith::terrain {

FbmRelief MakeFbmRelief(const TerrainConfig& c) {
  FbmRelief f;
  // Smallest grid octave: three grid cells long, below which the octaves would only alias.
  f.grid_octaves = std::max(1, static_cast<int>(std::ceil(std::log2(c.relief_wavelength_m / (3.0 * c.resolution_m)))));
  double variance = 0.0;  // of the octave sum, in units of one octave's variance
  for (int i = 0; i < f.grid_octaves; ++i) variance += std::pow(c.roughness, 2.0 * i);
  f.scale_m = static_cast<float>(c.relief_m / (noise::Gradient2StdDev() * std::sqrt(variance)));
  f.seed = static_cast<uint32_t>(Rng(c.seed, "terrain.fbm").Next());
  f.wavelength_m = static_cast<float>(c.relief_wavelength_m);
  f.gain = static_cast<float>(c.roughness);
  return f;
}

MicroRelief::MicroRelief(const FbmRelief& fbm) {
  float amplitude = fbm.scale_m * std::pow(fbm.gain, static_cast<float>(fbm.grid_octaves));
  for (int k = 0; k < kMaxOctaves; ++k, amplitude *= fbm.gain) {
    const int i = fbm.grid_octaves + k;  // the fBm's own octave index: its seed and lattice offset
    const float frequency = std::ldexp(1.0f / fbm.wavelength_m, i);
    if (1.0f / frequency < kMinWavelengthM || amplitude == 0.0f) break;
    noise::Lanes4& lane = lanes_[k / 4];
    lane.freq[k % 4] = frequency;
    lane.offset[k % 4] = 17.31f * static_cast<float>(i);
    lane.seed[k % 4] = fbm.seed + 0x9e37u * static_cast<uint32_t>(i);
    lane.weight[k % 4] = amplitude * frequency;
    wavelength_[k] = 1.0f / frequency;
    octaves_ = k + 1;
  }
}

namespace {

[[maybe_unused]] inline float FadeSlope(float t) { return 30.0f * t * t * (t - 1.0f) * (t - 1.0f); }

/// ∂n/∂dx, ∂n/∂dy of one Gradient2 octave at lattice coordinates (px, py).
[[maybe_unused]] Eigen::Vector2f GradientSlope(float px, float py, uint32_t seed) {
  const float fx = std::floor(px), fy = std::floor(py);
  const int32_t ix = static_cast<int32_t>(fx), iy = static_cast<int32_t>(fy);
  const float dx = px - fx, dy = py - fy;
  const uint32_t h[4] = {noise::HashCell(ix, iy, seed), noise::HashCell(ix + 1, iy, seed),
                         noise::HashCell(ix, iy + 1, seed), noise::HashCell(ix + 1, iy + 1, seed)};
  float gx[4], gy[4];
  for (int k = 0; k < 4; ++k) {
    gx[k] = (h[k] & 1u) ? -1.0f : 1.0f;
    gy[k] = (h[k] & 2u) ? -1.0f : 1.0f;
  }
  const float n00 = gx[0] * dx + gy[0] * dy, n10 = gx[1] * (dx - 1.0f) + gy[1] * dy;
  const float n01 = gx[2] * dx + gy[2] * (dy - 1.0f), n11 = gx[3] * (dx - 1.0f) + gy[3] * (dy - 1.0f);
  const float u = noise::Fade(dx), v = noise::Fade(dy), du = FadeSlope(dx), dv = FadeSlope(dy);
  const float a = noise::Lerp(n00, n10, u), b = noise::Lerp(n01, n11, u);
  const float ax = noise::Lerp(gx[0], gx[1], u) + du * (n10 - n00), bx = noise::Lerp(gx[2], gx[3], u) + du * (n11 - n01);
  const float ay = noise::Lerp(gy[0], gy[1], u), by = noise::Lerp(gy[2], gy[3], u);
  return {ax + v * (bx - ax), ay + v * (by - ay) + dv * (b - a)};
}

#if defined(__SSE4_1__)
/// Σ_l weight[l] · (∂n/∂dx, ∂n/∂dy) of four Gradient2 lanes in one SSE pass (the scalar
/// GradientSlope lane by lane).
Eigen::Vector2f SlopeSum4(float x, float y, const noise::Lanes4& lanes, const float weight[4]) {
  using namespace noise::detail;
  const __m128 freq = _mm_loadu_ps(lanes.freq), offset = _mm_loadu_ps(lanes.offset);
  const __m128 px = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(x), freq), offset);
  const __m128 py = _mm_sub_ps(_mm_mul_ps(_mm_set1_ps(y), freq), offset);
  const __m128 fx = _mm_floor_ps(px), fy = _mm_floor_ps(py);
  const __m128i ix = _mm_cvttps_epi32(fx), iy = _mm_cvttps_epi32(fy);
  const __m128i seed = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lanes.seed));
  const __m128i one = _mm_set1_epi32(1);
  const __m128i h00 = HashCell4(ix, iy, seed), h10 = HashCell4(_mm_add_epi32(ix, one), iy, seed);
  const __m128i h01 = HashCell4(ix, _mm_add_epi32(iy, one), seed);
  const __m128i h11 = HashCell4(_mm_add_epi32(ix, one), _mm_add_epi32(iy, one), seed);
  const __m128 unit = _mm_set1_ps(1.0f);
  // Corner gradient components ±1: bit 0 of the hash flips x, bit 1 flips y (noise::Grad2).
  const auto gx = [&](__m128i h) { return _mm_xor_ps(unit, _mm_castsi128_ps(_mm_slli_epi32(h, 31))); };
  const auto gy = [&](__m128i h) { return _mm_xor_ps(unit, _mm_castsi128_ps(_mm_slli_epi32(_mm_srli_epi32(h, 1), 31))); };
  const __m128 dx = _mm_sub_ps(px, fx), dy = _mm_sub_ps(py, fy);
  const __m128 dx1 = _mm_sub_ps(dx, unit), dy1 = _mm_sub_ps(dy, unit);
  const __m128 n00 = Grad4(h00, dx, dy), n10 = Grad4(h10, dx1, dy), n01 = Grad4(h01, dx, dy1), n11 = Grad4(h11, dx1, dy1);
  const __m128 u = Fade4(dx), v = Fade4(dy);
  const auto fade_slope = [&](__m128 t) {
    const __m128 t1 = _mm_sub_ps(t, unit);
    return _mm_mul_ps(_mm_set1_ps(30.0f), _mm_mul_ps(_mm_mul_ps(t, t), _mm_mul_ps(t1, t1)));
  };
  const __m128 du = fade_slope(dx), dv = fade_slope(dy);
  const __m128 a = Lerp4(n00, n10, u), b = Lerp4(n01, n11, u);
  const __m128 ax = _mm_add_ps(Lerp4(gx(h00), gx(h10), u), _mm_mul_ps(du, _mm_sub_ps(n10, n00)));
  const __m128 bx = _mm_add_ps(Lerp4(gx(h01), gx(h11), u), _mm_mul_ps(du, _mm_sub_ps(n11, n01)));
  const __m128 ay = Lerp4(gy(h00), gy(h10), u), by = Lerp4(gy(h01), gy(h11), u);
  const __m128 w = _mm_loadu_ps(weight);
  const __m128 sx = _mm_mul_ps(w, Lerp4(ax, bx, v));
  const __m128 sy = _mm_mul_ps(w, _mm_add_ps(Lerp4(ay, by, v), _mm_mul_ps(dv, _mm_sub_ps(b, a))));
  alignas(16) float ox[4], oy[4];
  _mm_store_ps(ox, sx);
  _mm_store_ps(oy, sy);
  return {(ox[0] + ox[2]) + (ox[1] + ox[3]), (oy[0] + oy[2]) + (oy[1] + oy[3])};
}
#else
Eigen::Vector2f SlopeSum4(float x, float y, const noise::Lanes4& lanes, const float weight[4]) {
  Eigen::Vector2f sum(0.0f, 0.0f);
  for (int l = 0; l < 4; ++l)
    if (weight[l] != 0.0f)
      sum += weight[l] * GradientSlope(x * lanes.freq[l] + lanes.offset[l], y * lanes.freq[l] - lanes.offset[l], lanes.seed[l]);
  return sum;
}
#endif

}  // namespace

Eigen::Vector2f MicroRelief::Slope(float x, float y, float footprint_m) const {
  Eigen::Vector2f slope(0.0f, 0.0f);
  for (int group = 0; group * 4 < octaves_; ++group) {
    float weight[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    bool any = false;
    for (int l = 0; l < 4 && group * 4 + l < octaves_; ++l) {
      const int k = group * 4 + l;
      const float fade = footprint_m > 0.0f ? std::min(1.0f, wavelength_[k] / footprint_m - 2.0f) : 1.0f;
      if (fade > 0.0f) {
        weight[l] = fade * lanes_[group].weight[l];
        any = true;
      }
    }
    // Octaves run coarse to fine: a group with nothing above the Nyquist limit ends the sum.
    if (!any) break;
    slope += SlopeSum4(x, y, lanes_[group], weight);
  }
  return slope;
}

}  // namespace regolith::terrain
