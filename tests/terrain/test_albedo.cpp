// The albedo field: range, mean, determinism, SIMD = scalar noise, and pixel-scale contrast.
#include <gtest/gtest.h>

#include <cmath>

#include "terrain/albedo.h"
#include "terrain/noise_avx2.h"
#include "terrain/noise_simd.h"

namespace regolith::terrain {
namespace {

TEST(Noise, SimdLanesEqualScalarGradientNoise) {
  noise::Lanes4 lanes;
  for (int l = 0; l < 4; ++l) {
    lanes.freq[l] = 0.37f * (l + 1);
    lanes.offset[l] = 1.3f * l;
    lanes.seed[l] = 11u + 7u * l;
    lanes.weight[l] = 1.0f / (l + 1);
  }
  for (int i = 0; i < 1000; ++i) {
    const float x = -50.0f + 0.1037f * i, y = 20.0f - 0.0771f * i;
    float expected = 0.0f;
    for (int l = 0; l < 4; ++l)
      expected += lanes.weight[l] * noise::Gradient2(x * lanes.freq[l] + lanes.offset[l], y * lanes.freq[l] - lanes.offset[l], lanes.seed[l]);
    EXPECT_NEAR(noise::GradientSum4(x, y, lanes), expected, 1e-6f) << "at " << x << ", " << y;
  }
}

TEST(Noise, Avx2GroupsEqualSseGroupsBitForBit) {
  if (!noise::HasAvx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  noise::Lanes4 groups[3];
  for (int l = 0; l < 12; ++l) {
    groups[l / 4].freq[l % 4] = 0.25f * (l + 1);
    groups[l / 4].offset[l % 4] = 17.31f * l;
    groups[l / 4].seed[l % 4] = 5u + 0x9e37u * l;
    groups[l / 4].weight[l % 4] = 1.0f / (l + 1);
  }
  for (int n_groups = 1; n_groups <= 3; ++n_groups) {
    for (int i = 0; i < 2000; ++i) {
      const float x = -40.0f + 0.0437f * i, y = 13.0f - 0.0291f * i;
      float expected = 0.0f;
      for (int g = 0; g < n_groups; ++g) expected += noise::GradientSum4(x, y, groups[g]);
      ASSERT_EQ(noise::GradientSumGroupsAvx2(x, y, groups, n_groups), expected)
          << "groups " << n_groups << " at " << x << ", " << y;
    }
  }
}

TEST(Noise, GradientNoiseVanishesOnTheLatticeAndIsContinuous) {
  EXPECT_EQ(noise::Gradient2(3.0f, -2.0f, 9u), 0.0f);
  EXPECT_NEAR(noise::Gradient2(3.5f, -2.5f, 9u), noise::Gradient2(3.5001f, -2.5f, 9u), 1e-3f);
  EXPECT_GT(noise::Gradient2StdDev(), 0.1f);
}

TEST(Albedo, RangeMeanAndDeterminism) {
  AlbedoConfig config;
  config.mean = 0.2;
  const AlbedoField a(config, 3), b(config, 3), other(config, 4);
  double sum = 0.0;
  int differ = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f p(0.0173f * (i % 200) - 2.0f, 0.0191f * (i / 200) - 2.0f, 0.0f);
    const float v = a.At(p);
    ASSERT_GE(v, 0.01f);
    ASSERT_LE(v, 1.0f);
    ASSERT_EQ(v, b.At(p)) << "same seed, same albedo";
    differ += v != other.At(p);
    sum += v;
  }
  EXPECT_NEAR(sum / n, config.mean, 0.15 * config.mean) << "mean albedo";
  EXPECT_GT(differ, n / 2) << "another seed, another field";
}

TEST(Albedo, HasContrastAtPixelScale) {
  // A pixel covers ~5 mm at 3 m: neighbouring samples 5 mm apart must differ noticeably, or ORB and
  // SGM find nothing on the ground.
  AlbedoConfig config;
  const AlbedoField field(config, 1);
  double relative = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f p(0.0311f * (i % 100), 0.0277f * (i / 100), 0.0f);
    const float a = field.At(p), b = field.At(p + Eigen::Vector3f(0.005f, 0.0f, 0.0f));
    relative += std::abs(a - b) / (0.5 * (a + b));
  }
  EXPECT_GT(relative / n, 0.08) << "mean relative albedo change over 5 mm";
}

TEST(Albedo, RockAlbedoVariesAroundItsMean) {
  const AlbedoField field(AlbedoConfig{}, 1);
  double sum = 0.0, sum2 = 0.0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const float v = field.RockAt(Eigen::Vector3f(0.003f * i, 0.1f, 0.002f * (i % 50)), 0.3f);
    sum += v;
    sum2 += double(v) * v;
  }
  EXPECT_NEAR(sum / n, 0.3, 0.05);
  EXPECT_GT(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 0.02) << "rock surfaces are textured";
}

}  // namespace
}  // namespace regolith::terrain
