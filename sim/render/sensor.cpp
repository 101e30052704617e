#include "sim/render/sensor.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "sim/render/hash_random.h"

namespace regolith::sim {

namespace {
constexpr int kLutSize = 65536;
}

SensorModel::SensorModel(const SensorConfig& config, const PinholeCamera& camera)
    : config_(config), camera_(camera), gamma_lut_(kLutSize) {
  for (int i = 0; i < kLutSize; ++i) {
    const double v = std::pow(static_cast<double>(i) / (kLutSize - 1), config.gamma);
    gamma_lut_[i] = static_cast<uint8_t>(std::lround(255.0 * v));  // quantisation: round to DN
  }
}

double SensorModel::ExposureFor(const cv::Mat& radiance) const {
  if (!config_.auto_exposure) return config_.exposure * config_.full_well_e;
  // 99th percentile over a regular subsample (every 3rd pixel of every 3rd row): deterministic.
  std::vector<float> values;
  values.reserve(static_cast<size_t>(radiance.rows / 3 + 1) * (radiance.cols / 3 + 1));
  for (int v = 0; v < radiance.rows; v += 3) {
    const float* row = radiance.ptr<float>(v);
    for (int u = 0; u < radiance.cols; u += 3) values.push_back(row[u]);
  }
  const size_t k = static_cast<size_t>(0.99 * (values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  const double p99 = values[k];
  if (!(p99 > 0.0)) return config_.full_well_e;  // black scene: keep unit gain
  return 0.9 * config_.full_well_e / p99;
}

cv::Mat SensorModel::Expose(const cv::Mat& radiance, double electrons_per_radiance, uint64_t noise_key) const {
  cv::Mat out(radiance.size(), CV_8UC1);
  const float gain = static_cast<float>(electrons_per_radiance);
  const float full_well = static_cast<float>(config_.full_well_e);
  const float read_sigma = static_cast<float>(config_.read_noise_e);
  const float vignetting = static_cast<float>(config_.vignetting);
  const float to_lut = (kLutSize - 1) / full_well;
  tbb::parallel_for(tbb::blocked_range<int>(0, radiance.rows), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v < r.end(); ++v) {
      const float* in = radiance.ptr<float>(v);
      uint8_t* dst = out.ptr<uint8_t>(v);
      const float yn = static_cast<float>((v - camera_.cy) / camera_.fy);
      for (int u = 0; u < radiance.cols; ++u) {
        float e = gain * in[u];
        if (vignetting > 0.0f) {
          // Natural vignetting cos^4(theta) of the off-axis angle, blended by the strength.
          const float xn = static_cast<float>((u - camera_.cx) / camera_.fx);
          const float c2 = 1.0f / (1.0f + xn * xn + yn * yn);
          e *= (1.0f - vignetting) + vignetting * c2 * c2;
        }
        if (config_.noise) {
          float n_shot, n_read;
          TwoNormals(HashCombine(noise_key, static_cast<uint64_t>(v) * radiance.cols + u), &n_shot, &n_read);
          e += std::sqrt(std::max(e, 0.0f)) * n_shot + read_sigma * n_read;
        }
        const int idx = static_cast<int>(std::clamp(e, 0.0f, full_well) * to_lut + 0.5f);
        dst[u] = gamma_lut_[idx];
      }
    }
  });
  return out;
}

}  // namespace regolith::sim
