// FitPowerSpectrum recovers the exponent of synthetic 1/f^α images (random phases, seeded) and
// gives ~0 for white noise; bad input is a failed fit with a reason.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>
#include <random>

#include "sim/render/image_statistics.h"

namespace regolith::sim {
namespace {

/// A w x h image whose power spectrum is f^-alpha (amplitude f^(-alpha/2)), random phases.
cv::Mat PowerLawImage(int w, int h, double alpha, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  cv::Mat spectrum(h, w, CV_64FC2, cv::Scalar(0, 0));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double fy = (v <= h / 2 ? v : v - h) / static_cast<double>(h);
      const double fx = (u <= w / 2 ? u : u - w) / static_cast<double>(w);
      const double f = std::hypot(fx, fy);
      if (f == 0.0) continue;
      const double a = std::pow(f, -alpha / 2), p = phase(rng);
      spectrum.at<cv::Vec2d>(v, u) = cv::Vec2d(a * std::cos(p), a * std::sin(p));
    }
  cv::Mat image;
  cv::dft(spectrum, image, cv::DFT_INVERSE | cv::DFT_REAL_OUTPUT);
  return image;
}

TEST(PowerSpectrum, RecoversTheExponentOfPowerLawImages) {
  for (double alpha : {1.0, 2.0, 2.8}) {
    cv::Mat image = PowerLawImage(344, 256, alpha, 11);
    cv::Mat f;
    image.convertTo(f, CV_32F);
    const PowerSpectrumFit fit = FitPowerSpectrum(f);
    ASSERT_TRUE(fit.ok) << fit.reason;
    EXPECT_NEAR(fit.alpha, alpha, 0.15) << "synthetic alpha " << alpha;
    EXPECT_GT(fit.r2, 0.9);
  }
  cv::Mat white(256, 344, CV_32F);
  cv::randn(white, 0.0, 1.0);
  EXPECT_NEAR(FitPowerSpectrum(white).alpha, 0.0, 0.15) << "white noise is flat";
}

TEST(PowerSpectrum, BadInputIsAFailedFitWithAReason) {
  EXPECT_FALSE(FitPowerSpectrum(cv::Mat()).ok);
  EXPECT_FALSE(FitPowerSpectrum(cv::Mat(8, 8, CV_8UC1, cv::Scalar(3))).reason.empty());
  EXPECT_FALSE(FitPowerSpectrum(cv::Mat(64, 64, CV_8UC1, cv::Scalar(3))).ok) << "a flat image has no spectrum";
  PowerSpectrumConfig bad;
  bad.f_max_cycles_px = 0.7;
  EXPECT_FALSE(FitPowerSpectrum(cv::Mat(64, 64, CV_8UC1, cv::Scalar(3)), bad).ok);
}

}  // namespace
}  // namespace regolith::sim
