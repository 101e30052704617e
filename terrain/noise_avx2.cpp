#include "terrain/noise_avx2.h"

#if defined(__x86_64__) && defined(__GNUC__) && defined(__SSE4_1__)
#include <immintrin.h>
#define REGOLITH_NOISE_AVX2 1
#endif

namespace regolith::terrain::noise {

#if defined(REGOLITH_NOISE_AVX2)
namespace {

#define REGOLITH_AVX2 __attribute__((target("avx2")))

REGOLITH_AVX2 inline __m256i Mix8(__m256i h) {
  h = _mm256_xor_si256(h, _mm256_srli_epi32(h, 16));
  h = _mm256_mullo_epi32(h, _mm256_set1_epi32(0x7feb352d));
  h = _mm256_xor_si256(h, _mm256_srli_epi32(h, 15));
  h = _mm256_mullo_epi32(h, _mm256_set1_epi32(static_cast<int>(0x846ca68bu)));
  return _mm256_xor_si256(h, _mm256_srli_epi32(h, 16));
}

REGOLITH_AVX2 inline __m256 Grad8(__m256i h, __m256 dx, __m256 dy) {
  const __m256 sx = _mm256_castsi256_ps(_mm256_slli_epi32(h, 31));
  const __m256 sy = _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_srli_epi32(h, 1), 31));
  return _mm256_add_ps(_mm256_xor_ps(dx, sx), _mm256_xor_ps(dy, sy));
}

REGOLITH_AVX2 inline __m256 Fade8(__m256 t) {
  const __m256 inner = _mm256_add_ps(
      _mm256_mul_ps(t, _mm256_sub_ps(_mm256_mul_ps(t, _mm256_set1_ps(6.0f)), _mm256_set1_ps(15.0f))),
      _mm256_set1_ps(10.0f));
  return _mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(t, t), t), inner);
}

REGOLITH_AVX2 inline __m256 Lerp8(__m256 a, __m256 b, __m256 t) {
  return _mm256_add_ps(a, _mm256_mul_ps(t, _mm256_sub_ps(b, a)));
}

/// The horizontal sum of GradientSum4: (l0 + l2) + (l1 + l3).
REGOLITH_AVX2 inline float HorizontalSum4(__m128 v) {
  __m128 sum = _mm_add_ps(v, _mm_movehl_ps(v, v));
  sum = _mm_add_ss(sum, _mm_shuffle_ps(sum, sum, 1));
  return _mm_cvtss_f32(sum);
}

/// The weighted noise of two Lanes4 groups (8 lanes), as in GradientSum4, before the horizontal sums.
REGOLITH_AVX2 __m256 Weighted8(float x, float y, const Lanes4& a, const Lanes4& b) {
  const __m256 freq = _mm256_setr_m128(_mm_loadu_ps(a.freq), _mm_loadu_ps(b.freq));
  const __m256 offset = _mm256_setr_m128(_mm_loadu_ps(a.offset), _mm_loadu_ps(b.offset));
  const __m256 weight = _mm256_setr_m128(_mm_loadu_ps(a.weight), _mm_loadu_ps(b.weight));
  const __m256i seed = _mm256_setr_m128i(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a.seed)),
                                         _mm_loadu_si128(reinterpret_cast<const __m128i*>(b.seed)));
  const __m256 px = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(x), freq), offset);
  const __m256 py = _mm256_sub_ps(_mm256_mul_ps(_mm256_set1_ps(y), freq), offset);
  const __m256 fx = _mm256_floor_ps(px), fy = _mm256_floor_ps(py);
  const __m256i kA = _mm256_set1_epi32(static_cast<int>(0x8da6b343u));
  const __m256i kB = _mm256_set1_epi32(static_cast<int>(0xd8163841u));
  const __m256i ixa = _mm256_mullo_epi32(_mm256_cvttps_epi32(fx), kA), ixa1 = _mm256_add_epi32(ixa, kA);
  const __m256i iyb = _mm256_mullo_epi32(_mm256_cvttps_epi32(fy), kB), iyb1 = _mm256_add_epi32(iyb, kB);
  const __m256i row0 = _mm256_xor_si256(seed, iyb), row1 = _mm256_xor_si256(seed, iyb1);
  const __m256 unit = _mm256_set1_ps(1.0f);
  const __m256 dx = _mm256_sub_ps(px, fx), dy = _mm256_sub_ps(py, fy);
  const __m256 dx1 = _mm256_sub_ps(dx, unit), dy1 = _mm256_sub_ps(dy, unit);
  const __m256 n00 = Grad8(Mix8(_mm256_xor_si256(row0, ixa)), dx, dy);
  const __m256 n10 = Grad8(Mix8(_mm256_xor_si256(row0, ixa1)), dx1, dy);
  const __m256 n01 = Grad8(Mix8(_mm256_xor_si256(row1, ixa)), dx, dy1);
  const __m256 n11 = Grad8(Mix8(_mm256_xor_si256(row1, ixa1)), dx1, dy1);
  const __m256 u = Fade8(dx), v = Fade8(dy);
  return _mm256_mul_ps(Lerp8(Lerp8(n00, n10, u), Lerp8(n01, n11, u), v), weight);
}

}  // namespace

bool HasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

REGOLITH_AVX2 float GradientSumGroupsAvx2(float x, float y, const Lanes4* groups, int n_groups) {
  float sum = 0.0f;
  int g = 0;
  for (; g + 1 < n_groups; g += 2) {
    const __m256 w = Weighted8(x, y, groups[g], groups[g + 1]);
    sum += HorizontalSum4(_mm256_castps256_ps128(w));
    sum += HorizontalSum4(_mm256_extractf128_ps(w, 1));
  }
  if (g < n_groups) sum += GradientSum4(x, y, groups[g]);
  return sum;
}

#else
bool HasAvx2() { return false; }
float GradientSumGroupsAvx2(float x, float y, const Lanes4* groups, int n_groups) {
  float sum = 0.0f;
  for (int g = 0; g < n_groups; ++g) sum += GradientSum4(x, y, groups[g]);
  return sum;
}
#endif

}  // namespace regolith::terrain::noise
