#include "slam/submap/keyframe.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "slam/frontend/stereo_depth.h"

namespace regolith::slam {
namespace {

/// Strongest features per grid cell, taken round-robin (rank 0 of every cell, then rank 1, ...)
/// so that the total cap does not undo the spatial balance.
std::vector<cv::KeyPoint> Bucket(const std::vector<cv::KeyPoint>& candidates, cv::Size size,
                                 const KeyframeConfig& config) {
  const int cells = config.grid_cols * config.grid_rows;
  std::vector<std::vector<cv::KeyPoint>> buckets(static_cast<size_t>(cells));
  for (const cv::KeyPoint& kp : candidates) {
    const int cx = std::clamp(static_cast<int>(kp.pt.x * config.grid_cols / size.width), 0, config.grid_cols - 1);
    const int cy = std::clamp(static_cast<int>(kp.pt.y * config.grid_rows / size.height), 0, config.grid_rows - 1);
    buckets[static_cast<size_t>(cy * config.grid_cols + cx)].push_back(kp);
  }
  for (auto& b : buckets)
    std::stable_sort(b.begin(), b.end(), [](const cv::KeyPoint& a, const cv::KeyPoint& c) {
      return a.response > c.response;
    });
  std::vector<cv::KeyPoint> kept;
  for (int rank = 0; rank < config.max_per_cell; ++rank)
    for (const auto& b : buckets) {
      if (static_cast<int>(kept.size()) >= config.max_features) return kept;
      if (rank < static_cast<int>(b.size())) kept.push_back(b[static_cast<size_t>(rank)]);
    }
  return kept;
}

/// Disparity at a subpixel location: bilinear where the four neighbours are valid and agree
/// within 1 px (one surface), else the nearest pixel's value (≤ 0 = none).
float SampleDisparity(const cv::Mat& disparity_px, const cv::Point2f& pt) {
  const int u0 = static_cast<int>(std::floor(pt.x)), v0 = static_cast<int>(std::floor(pt.y));
  if (u0 >= 0 && v0 >= 0 && u0 + 1 < disparity_px.cols && v0 + 1 < disparity_px.rows) {
    const float d00 = disparity_px.at<float>(v0, u0), d01 = disparity_px.at<float>(v0, u0 + 1);
    const float d10 = disparity_px.at<float>(v0 + 1, u0), d11 = disparity_px.at<float>(v0 + 1, u0 + 1);
    const float lo = std::min({d00, d01, d10, d11}), hi = std::max({d00, d01, d10, d11});
    if (lo > 0.0f && hi - lo < 1.0f) {
      const float a = pt.x - u0, b = pt.y - v0;
      return (1 - b) * ((1 - a) * d00 + a * d01) + b * ((1 - a) * d10 + a * d11);
    }
  }
  const int u = std::clamp(static_cast<int>(std::lround(pt.x)), 0, disparity_px.cols - 1);
  const int v = std::clamp(static_cast<int>(std::lround(pt.y)), 0, disparity_px.rows - 1);
  return disparity_px.at<float>(v, u);
}

}  // namespace

bool KeyframeConfig::IsValid(std::string* why) const {
  using config::Fail;
  if (!config::Validate(*this, why)) return false;
  if (detect_features < max_features)
    return Fail(why, "detect_features: " + std::to_string(detect_features) + " must be >= max_features (" +
                         std::to_string(max_features) + ")");
  if (!(max_depth_m > min_depth_m))
    return Fail(why, "max_depth_m: " + config::ShortestText(max_depth_m) + " must be > min_depth_m (" +
                         config::ShortestText(min_depth_m) + ")");
  return true;
}

int Keyframe::NumWithDepth() const {
  return static_cast<int>(std::count_if(p_cam.begin(), p_cam.end(), [](const auto& p) { return p.has_value(); }));
}

void ExtractKeyframeFeatures(const cv::Mat& left, const cv::Mat& disparity_px,
                             const StereoCalibration& calib, const KeyframeConfig& config,
                             Keyframe* kf) {
  if (left.empty() || left.type() != CV_8UC1 || disparity_px.type() != CV_32F ||
      disparity_px.size() != left.size())
    throw std::invalid_argument("ExtractKeyframeFeatures: need a CV_8UC1 image and a CV_32F disparity of equal size");
  cv::Ptr<cv::ORB> orb = cv::ORB::create(config.detect_features, static_cast<float>(config.pyramid_scale),
                                         config.pyramid_levels, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31,
                                         config.fast_threshold);
  std::vector<cv::KeyPoint> candidates;
  orb->detect(left, candidates);
  kf->keypoints = Bucket(candidates, left.size(), config);
  orb->compute(left, kf->keypoints, kf->descriptors);  // may drop keypoints at the border
  kf->p_cam.assign(kf->keypoints.size(), std::nullopt);
  for (size_t i = 0; i < kf->keypoints.size(); ++i) {
    const cv::Point2f& pt = kf->keypoints[i].pt;
    const float d = SampleDisparity(disparity_px, pt);
    if (!(d > 0.0f)) continue;
    const Eigen::Vector3d p = BackProject(pt.x, pt.y, d, calib);
    if (p.z() >= config.min_depth_m && p.z() <= config.max_depth_m) kf->p_cam[i] = p;
  }
  kf->image_scale = config.image_scale;
  kf->K = calib.K;
  kf->baseline_m = calib.baseline_m;
  if (config.image_scale < 1.0)
    cv::resize(left, kf->image, cv::Size(), config.image_scale, config.image_scale, cv::INTER_AREA);
  else
    kf->image = left.clone();
}

}  // namespace regolith::slam
