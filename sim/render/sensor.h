#pragma once
// Camera sensor after EMVA 1288: electrons = exposure · irradiance, shot noise (Poisson, Gaussian
// approximation), read noise, saturation at the full well, gamma, 8-bit quantisation.
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "sim/render/camera.h"
#include "sim/render/renderer.h"

namespace regolith::sim {

class SensorModel {
 public:
  SensorModel(const SensorConfig& config, const PinholeCamera& camera);
  /// Electrons per unit radiance (L/E_sun) for this image: auto = the 99th percentile maps to
  /// 90 % of the full well; fixed = exposure · full_well.
  double ExposureFor(const cv::Mat& radiance) const;
  /// CV_8UC1 image of a CV_32FC1 radiance image; noise drawn from (noise_key, pixel index).
  cv::Mat Expose(const cv::Mat& radiance, double electrons_per_radiance, uint64_t noise_key) const;

 private:
  SensorConfig config_;
  PinholeCamera camera_;
  std::vector<uint8_t> gamma_lut_;  // normalised signal (65536 steps) -> 8-bit value
  std::vector<float> normal_table_;  // standard-normal quantiles, indexed by 16 random bits
};

}  // namespace regolith::sim
