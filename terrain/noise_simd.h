#pragma once
// Four lanes of 2D gradient noise in one SSE4.1 evaluation, bit-identical to noise::Gradient2
// (same hash, diagonal gradients and quintic fade); a scalar loop where SSE4.1 is unavailable.
#include "terrain/noise.h"

#if defined(__SSE4_1__)
#include <smmintrin.h>
#endif

namespace regolith::terrain::noise {

/// Four independent lanes of 2D gradient noise evaluated together (SSE4.1 when available):
/// sum_l weight[l] · Gradient2(x · freq[l] + offset[l], y · freq[l] - offset[l], seed[l]).
struct Lanes4 {
  float freq[4] = {0, 0, 0, 0};
  float offset[4] = {0, 0, 0, 0};
  uint32_t seed[4] = {0, 0, 0, 0};
  float weight[4] = {0, 0, 0, 0};
};

#if defined(__SSE4_1__)
namespace detail {
/// The mixing rounds of HashCell on h = seed ^ ix·A ^ iy·B, four lanes.
inline __m128i Mix4(__m128i h) {
  h = _mm_xor_si128(h, _mm_srli_epi32(h, 16));
  h = _mm_mullo_epi32(h, _mm_set1_epi32(0x7feb352d));
  h = _mm_xor_si128(h, _mm_srli_epi32(h, 15));
  h = _mm_mullo_epi32(h, _mm_set1_epi32(static_cast<int>(0x846ca68bu)));
  return _mm_xor_si128(h, _mm_srli_epi32(h, 16));
}
/// HashCell of four lattice points.
inline __m128i HashCell4(__m128i ix, __m128i iy, __m128i seed) {
  return Mix4(_mm_xor_si128(seed, _mm_xor_si128(_mm_mullo_epi32(ix, _mm_set1_epi32(static_cast<int>(0x8da6b343u))),
                                                _mm_mullo_epi32(iy, _mm_set1_epi32(static_cast<int>(0xd8163841u))))));
}
inline __m128 Grad4(__m128i h, __m128 dx, __m128 dy) {
  const __m128 sx = _mm_castsi128_ps(_mm_slli_epi32(h, 31));
  const __m128 sy = _mm_castsi128_ps(_mm_slli_epi32(_mm_srli_epi32(h, 1), 31));
  return _mm_add_ps(_mm_xor_ps(dx, sx), _mm_xor_ps(dy, sy));
}
inline __m128 Fade4(__m128 t) {
  const __m128 inner = _mm_add_ps(_mm_mul_ps(t, _mm_sub_ps(_mm_mul_ps(t, _mm_set1_ps(6.0f)), _mm_set1_ps(15.0f))),
                                  _mm_set1_ps(10.0f));
  return _mm_mul_ps(_mm_mul_ps(_mm_mul_ps(t, t), t), inner);
}
inline __m128 Lerp4(__m128 a, __m128 b, __m128 t) { return _mm_add_ps(a, _mm_mul_ps(t, _mm_sub_ps(b, a))); }
}  // namespace detail

inline float GradientSum4(float x, float y, const Lanes4& lanes) {
  using namespace detail;
  const __m128 freq = _mm_loadu_ps(lanes.freq), offset = _mm_loadu_ps(lanes.offset);
  const __m128 px = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(x), freq), offset);
  const __m128 py = _mm_sub_ps(_mm_mul_ps(_mm_set1_ps(y), freq), offset);
  const __m128 fx = _mm_floor_ps(px), fy = _mm_floor_ps(py);
  const __m128i ix = _mm_cvttps_epi32(fx), iy = _mm_cvttps_epi32(fy);
  // HashCell of the four corners: (ix + 1)·A = ix·A + A in wrapping 32-bit arithmetic, so two
  // multiplies serve all four corners (bit-identical to the scalar hash).
  const __m128i kA = _mm_set1_epi32(static_cast<int>(0x8da6b343u)), kB = _mm_set1_epi32(static_cast<int>(0xd8163841u));
  const __m128i ixa = _mm_mullo_epi32(ix, kA), ixa1 = _mm_add_epi32(ixa, kA);
  const __m128i iyb = _mm_mullo_epi32(iy, kB), iyb1 = _mm_add_epi32(iyb, kB);
  const __m128i seed = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lanes.seed));
  const __m128i row0 = _mm_xor_si128(seed, iyb), row1 = _mm_xor_si128(seed, iyb1);
  const __m128 dx = _mm_sub_ps(px, fx), dy = _mm_sub_ps(py, fy), unit = _mm_set1_ps(1.0f);
  const __m128 dx1 = _mm_sub_ps(dx, unit), dy1 = _mm_sub_ps(dy, unit);
  const __m128 n00 = Grad4(Mix4(_mm_xor_si128(row0, ixa)), dx, dy);
  const __m128 n10 = Grad4(Mix4(_mm_xor_si128(row0, ixa1)), dx1, dy);
  const __m128 n01 = Grad4(Mix4(_mm_xor_si128(row1, ixa)), dx, dy1);
  const __m128 n11 = Grad4(Mix4(_mm_xor_si128(row1, ixa1)), dx1, dy1);
  const __m128 u = Fade4(dx), v = Fade4(dy);
  __m128 sum = _mm_mul_ps(Lerp4(Lerp4(n00, n10, u), Lerp4(n01, n11, u), v), _mm_loadu_ps(lanes.weight));
  sum = _mm_add_ps(sum, _mm_movehl_ps(sum, sum));
  sum = _mm_add_ss(sum, _mm_shuffle_ps(sum, sum, 1));
  return _mm_cvtss_f32(sum);
}
#else
inline float GradientSum4(float x, float y, const Lanes4& lanes) {
  float sum = 0.0f;
  for (int l = 0; l < 4; ++l)
    sum += lanes.weight[l] * Gradient2(x * lanes.freq[l] + lanes.offset[l], y * lanes.freq[l] - lanes.offset[l], lanes.seed[l]);
  return sum;
}
#endif

}  // namespace regolith::terrain::noise
