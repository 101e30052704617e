// The albedo field is evaluated once per rendered pixel, so it is a handful of hashed lattice
// lookups: a gradient-noise fBm for the metre-to-centimetre structure, two octaves of value noise
// for the millimetre regolith speckle, and two layers of "pebbles" (one hashed spot per lattice
// cell, a single lookup each) whose sharp edges give the corners ORB and SGM need at pixel scale.
#include <algorithm>
#include <array>
#include <vector>
#include <cmath>
#include <sstream>

#include "terrain/albedo.h"
#include "terrain/noise.h"
#include "terrain/noise_avx2.h"

namespace regolith::terrain {
namespace {

uint32_t LayerSeed(uint64_t seed, uint32_t layer) {
  return static_cast<uint32_t>(noise::Mix64(seed * 0x9e3779b97f4a7c15ULL + layer));
}

// One pebble per lattice cell with probability `density`: a disc inside the cell, albedo offset in
// [-1, 1] (dark and bright clasts); 0 outside the disc. Two layers (cells of s and s / 2.5), the
// second at 0.7 weight, evaluated as two SIMD lanes (the scalar form below is the reference).
#if defined(__SSE4_1__)
/// The two pebble layers at once, p0 + 0.7·p1, bit-identical to the scalar sum (the
/// same operations lane by lane); lanes 2 and 3 are unused.
float PebbleLayers(float x, float y, float inv_cell, float density, const uint32_t seeds[2], float w0, float w1) {
  const __m128 inv = _mm_setr_ps(inv_cell, 2.5f * inv_cell, inv_cell, inv_cell);
  const __m128 u = _mm_mul_ps(_mm_set1_ps(x), inv), v = _mm_mul_ps(_mm_set1_ps(y), inv);
  const __m128 fu = _mm_floor_ps(u), fv = _mm_floor_ps(v);
  const __m128i seed = _mm_setr_epi32(static_cast<int>(seeds[0]), static_cast<int>(seeds[1]), 0, 0);
  const __m128i h = noise::detail::HashCell4(_mm_cvttps_epi32(fu), _mm_cvttps_epi32(fv), seed);
  const __m128i g = noise::detail::HashCell4(h, _mm_set1_epi32(0x5bd1e995), seed);
  const __m128i byte = _mm_set1_epi32(0xff);
  const __m128 to_unit = _mm_set1_ps(1.0f / 255.0f);
  const __m128 radius = _mm_add_ps(_mm_set1_ps(0.15f),
                                   _mm_mul_ps(_mm_set1_ps(0.25f), _mm_mul_ps(_mm_cvtepi32_ps(_mm_and_si128(g, byte)), to_unit)));
  const __m128 span = _mm_sub_ps(_mm_set1_ps(1.0f), _mm_mul_ps(_mm_set1_ps(2.0f), radius));
  const __m128 cx = _mm_add_ps(radius, _mm_mul_ps(span, _mm_mul_ps(_mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(g, 8), byte)), to_unit)));
  const __m128 cy = _mm_add_ps(radius, _mm_mul_ps(span, _mm_mul_ps(_mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(g, 16), byte)), to_unit)));
  const __m128 dx = _mm_sub_ps(_mm_sub_ps(u, fu), cx), dy = _mm_sub_ps(_mm_sub_ps(v, fv), cy);
  const __m128 r2 = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy));
  const __m128 unit = _mm_mul_ps(_mm_cvtepi32_ps(_mm_srli_epi32(h, 8)), _mm_set1_ps(1.0f / 16777216.0f));
  const __m128 inside = _mm_and_ps(_mm_cmplt_ps(unit, _mm_set1_ps(density)), _mm_cmple_ps(r2, _mm_mul_ps(radius, radius)));
  const __m128 offset = _mm_sub_ps(_mm_mul_ps(_mm_cvtepi32_ps(_mm_srli_epi32(g, 24)), _mm_set1_ps(2.0f / 255.0f)), _mm_set1_ps(1.0f));
  alignas(16) float p[4];
  _mm_store_ps(p, _mm_and_ps(offset, inside));
  return w0 * p[0] + (0.7f * w1) * p[1];
}
#else
float Pebble(float x, float y, float inv_cell, float density, uint32_t seed) {
  const float u = x * inv_cell, v = y * inv_cell;
  const float fu = std::floor(u), fv = std::floor(v);
  const uint32_t h = noise::HashCell(static_cast<int32_t>(fu), static_cast<int32_t>(fv), seed);
  const uint32_t g = noise::HashCell(static_cast<int32_t>(h), 0x5bd1e995, seed);
  const float radius = 0.15f + 0.25f * ((g & 0xffu) * (1.0f / 255.0f));
  const float cx = radius + (1.0f - 2.0f * radius) * (((g >> 8) & 0xffu) * (1.0f / 255.0f));
  const float cy = radius + (1.0f - 2.0f * radius) * (((g >> 16) & 0xffu) * (1.0f / 255.0f));
  const float dx = u - fu - cx, dy = v - fv - cy;
  // Branch-free: whether a cell holds a pebble is a coin flip, so a branch mispredicts half the time.
  const bool inside = (noise::ToUnit(h) < density) & (dx * dx + dy * dy <= radius * radius);
  const float offset = ((g >> 24) * (2.0f / 255.0f)) - 1.0f;
  return offset * static_cast<float>(inside);  // -0 outside a dark pebble: the same albedo as +0
}

float PebbleLayers(float x, float y, float inv_cell, float density, const uint32_t seeds[2], float w0, float w1) {
  return w0 * Pebble(x, y, inv_cell, density, seeds[0]) + (0.7f * w1) * Pebble(x, y, 2.5f * inv_cell, density, seeds[1]);
}
#endif

/// Weight of a layer of the given wavelength sampled footprint_m apart: 1 from three samples per
/// wavelength up, fading to 0 at two (Nyquist). footprint 0 keeps every layer (weight exactly 1).
inline float BandWeight(float wavelength_m, float footprint_m) {
  if (!(footprint_m > 0.0f)) return 1.0f;
  return std::clamp(wavelength_m / footprint_m - 2.0f, 0.0f, 1.0f);
}

}  // namespace

bool AlbedoConfig::IsValid(std::string* why) const { return config::Validate(*this, why); }

AlbedoField::AlbedoField(const AlbedoConfig& config, uint64_t seed) : config_(config), seed_(seed) {
  for (uint32_t i = 0; i < 7; ++i) layer_seed_[i] = LayerSeed(seed, i);
  inv_speckle_ = static_cast<float>(1.0 / config.speckle_scale_m);
  inv_pebble_ = static_cast<float>(1.0 / config.pebble_scale_m);
  inv_rock_ = static_cast<float>(1.0 / config.rock_scale_m);
  avx2_ = noise::HasAvx2();
  // Every octave is one SIMD lane: fBm octaves (gain 0.5, normalised to unit standard deviation:
  // variance (1 - 0.25^n) / 0.75 octaves) scaled by large_contrast, then two speckle octaves
  // (wavelengths s and 2s, weights 0.67, 0.33, unit deviation) scaled by speckle_contrast.
  const double sigma = noise::Gradient2StdDev();
  const double fbm_norm = 1.0 / (sigma * std::sqrt(std::max((1.0 - std::pow(0.25, config.octaves)) / 0.75, 1e-12)));
  const double speckle_norm = 1.0 / (sigma * std::sqrt(0.67 * 0.67 + 0.33 * 0.33));
  std::vector<std::array<double, 3>> lanes;  // frequency, weight, lane index (for seed and offset)
  for (int i = 0; i < config.octaves; ++i)
    lanes.push_back({std::ldexp(1.0 / config.large_scale_m, i), config.large_contrast * fbm_norm * std::pow(0.5, i), 0.0});
  lanes.push_back({1.0 / config.speckle_scale_m, config.speckle_contrast * speckle_norm * 0.67, 0.0});
  // The second speckle octave is twice as coarse, not finer: below a pixel (~5 mm at 3 m) noise only
  // aliases, differently in the left and right image, which hurts stereo matching.
  lanes.push_back({0.5 / config.speckle_scale_m, config.speckle_contrast * speckle_norm * 0.33, 0.0});
  lane_groups_ = static_cast<int>((lanes.size() + 3) / 4);
  for (size_t l = 0; l < lanes.size(); ++l) {
    noise::Lanes4& group = lanes_[l / 4];
    group.freq[l % 4] = static_cast<float>(lanes[l][0]);
    group.weight[l % 4] = static_cast<float>(lanes[l][1]);
    group.offset[l % 4] = 17.31f * static_cast<float>(l);  // lattices of octaves do not share the origin
    group.seed[l % 4] = layer_seed_[1] + 0x9e37u * static_cast<uint32_t>(l);
  }
}

float AlbedoField::At(const Eigen::Vector3f& p_world, float footprint_m) const {
  const float x = p_world.x(), y = p_world.y();
  const noise::Lanes4* lanes = lanes_;
  noise::Lanes4 faded[kMaxLaneGroups];
  if (footprint_m > 0.0f) {  // the same lanes with weights scaled by their band weight
    for (int g = 0; g < lane_groups_; ++g) {
      faded[g] = lanes_[g];
      for (int l = 0; l < 4; ++l)
        if (faded[g].freq[l] > 0.0f) faded[g].weight[l] *= BandWeight(1.0f / faded[g].freq[l], footprint_m);
    }
    lanes = faded;
  }
  float variation = 0.0f;
  if (avx2_ && lane_groups_ > 1) {  // bit-identical to the SSE passes below
    variation = noise::GradientSumGroupsAvx2(x, y, lanes, lane_groups_);
  } else {
    for (int g = 0; g < lane_groups_; ++g) variation += noise::GradientSum4(x, y, lanes[g]);
  }
  const float density = static_cast<float>(config_.pebble_density);
  const float cell = static_cast<float>(config_.pebble_scale_m);
  const float pebble = PebbleLayers(x, y, inv_pebble_, density, layer_seed_ + 4, BandWeight(cell, footprint_m),
                                    BandWeight(cell / 2.5f, footprint_m));
  const float albedo = static_cast<float>(config_.mean) * (1.0f + variation) *
                       (1.0f + static_cast<float>(config_.pebble_contrast) * pebble);
  return std::clamp(albedo, 0.01f, 1.0f);
}

float AlbedoField::RockAt(const Eigen::Vector3f& p_world, float rock_mean, float footprint_m) const {
  // Two skewed planar projections, so vertical faces are textured as well as tops.
  const float x = p_world.x(), y = p_world.y(), z = p_world.z();
  const float f = inv_rock_;
  const uint32_t s = layer_seed_[6];
  const float lambda = static_cast<float>(config_.rock_scale_m), speckle = static_cast<float>(config_.speckle_scale_m);
  const float a = BandWeight(lambda, footprint_m) * noise::Gradient2((x + 0.8f * z) * f, (y - 0.6f * z) * f, s) +
                  (0.5f * BandWeight(0.5f * lambda, footprint_m)) *
                      noise::Gradient2((y + 0.7f * z) * 2.0f * f, (x + 0.5f * z) * 2.0f * f, s + 1);
  const float grain = BandWeight(speckle, footprint_m) * noise::Value2((x + z) * inv_speckle_, (y - z) * inv_speckle_, s + 2);
  const float t = 1.0f + static_cast<float>(config_.rock_contrast) * (1.6f * a + 0.5f * grain);
  return std::clamp(rock_mean * t, 0.01f, 1.0f);
}

}  // namespace regolith::terrain
