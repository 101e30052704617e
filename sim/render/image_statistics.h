#pragma once
// Natural-image statistics of rendered images (issue 14). The radially averaged power spectrum of
// natural photographs falls as P(f) ∝ f^−α with α in [1.6, 3.0] (amplitude slopes −0.8 … −1.5 over
// 135 scenes: Tolhurst, Tadmor & Chao 1992, Ophthal. Physiol. Opt. 12, 229–232).
#include <opencv2/core.hpp>

#include <string>

namespace regolith::sim {

struct PowerSpectrumConfig {
  double f_min_cycles_px = 0.02;  ///< lower end of the fitted band [cycles/px]
  double f_max_cycles_px = 0.4;   ///< upper end of the fitted band [cycles/px]
  int bins = 24;                  ///< log-spaced radial bins over the band [-]
};

struct PowerSpectrumFit {
  bool ok = false;
  std::string reason;    ///< why the fit failed (empty when ok)
  double alpha = 0.0;    ///< −slope of log P against log f [-]
  double r2 = 0.0;       ///< coefficient of determination of the log-log line [-]
};

/// α of a grey image (CV_8UC1 or CV_32FC1): mean removed, 2D Hann window, |DFT|², radial average
/// over log-spaced bins of f = √(fx² + fy²) (fx, fy in cycles/px), least-squares line in log-log.
PowerSpectrumFit FitPowerSpectrum(const cv::Mat& image, const PowerSpectrumConfig& config = {});

}  // namespace regolith::sim
