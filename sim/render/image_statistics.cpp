#include "sim/render/image_statistics.h"

#include <cmath>
#include <vector>

namespace regolith::sim {

namespace {

/// The image as float, mean removed, multiplied by the separable Hann window.
cv::Mat Windowed(const cv::Mat& image) {
  cv::Mat f;
  image.convertTo(f, CV_32F);
  f -= cv::mean(f)[0];
  std::vector<float> wu(f.cols), wv(f.rows);
  for (int u = 0; u < f.cols; ++u) wu[u] = static_cast<float>(0.5 - 0.5 * std::cos(2.0 * M_PI * u / (f.cols - 1)));
  for (int v = 0; v < f.rows; ++v) wv[v] = static_cast<float>(0.5 - 0.5 * std::cos(2.0 * M_PI * v / (f.rows - 1)));
  for (int v = 0; v < f.rows; ++v) {
    float* row = f.ptr<float>(v);
    for (int u = 0; u < f.cols; ++u) row[u] *= wv[v] * wu[u];
  }
  return f;
}

}  // namespace

PowerSpectrumFit FitPowerSpectrum(const cv::Mat& image, const PowerSpectrumConfig& c) {
  PowerSpectrumFit fit;
  if (image.empty() || image.channels() != 1 || image.rows < 16 || image.cols < 16) {
    fit.reason = "image must be a single-channel image of at least 16x16 px";
    return fit;
  }
  if (!(c.f_min_cycles_px > 0.0 && c.f_max_cycles_px > c.f_min_cycles_px && c.f_max_cycles_px <= 0.5) || c.bins < 2) {
    fit.reason = "band must satisfy 0 < f_min < f_max <= 0.5 cycles/px with >= 2 bins";
    return fit;
  }
  cv::Mat spectrum;
  cv::dft(Windowed(image), spectrum, cv::DFT_COMPLEX_OUTPUT);
  const double log_lo = std::log(c.f_min_cycles_px), log_step = std::log(c.f_max_cycles_px / c.f_min_cycles_px) / c.bins;
  std::vector<double> sum(c.bins, 0.0);
  std::vector<int> count(c.bins, 0);
  for (int v = 0; v < spectrum.rows; ++v) {
    const double fy = (v <= spectrum.rows / 2 ? v : v - spectrum.rows) / static_cast<double>(spectrum.rows);
    const cv::Vec2f* row = spectrum.ptr<cv::Vec2f>(v);
    for (int u = 0; u < spectrum.cols; ++u) {
      const double fx = (u <= spectrum.cols / 2 ? u : u - spectrum.cols) / static_cast<double>(spectrum.cols);
      const double f = std::hypot(fx, fy);
      if (f < c.f_min_cycles_px || f >= c.f_max_cycles_px) continue;
      const int bin = std::min(c.bins - 1, static_cast<int>((std::log(f) - log_lo) / log_step));
      sum[bin] += static_cast<double>(row[u][0]) * row[u][0] + static_cast<double>(row[u][1]) * row[u][1];
      ++count[bin];
    }
  }
  // Least squares of y = log P against x = log f over the bins that hold any frequency.
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  int n = 0;
  for (int b = 0; b < c.bins; ++b) {
    if (count[b] == 0 || !(sum[b] > 0.0)) continue;
    const double x = log_lo + (b + 0.5) * log_step, y = std::log(sum[b] / count[b]);
    sx += x; sy += y; sxx += x * x; sxy += x * y; syy += y * y;
    ++n;
  }
  if (n < 3) {
    fit.reason = "fewer than 3 non-empty frequency bins (flat image?)";
    return fit;
  }
  const double vxx = sxx - sx * sx / n, vxy = sxy - sx * sy / n, vyy = syy - sy * sy / n;
  const double slope = vxy / vxx;
  fit.ok = true;
  fit.alpha = -slope;
  fit.r2 = vyy > 0.0 ? (vxy * vxy) / (vxx * vyy) : 1.0;
  return fit;
}

}  // namespace regolith::sim
