#include "slam/frontend/vio/feature_tracker.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace regolith::slam::vio {
namespace {

constexpr int kCornerBlock = 3;  // Shi–Tomasi neighbourhood [px], goodFeaturesToTrack's default
const cv::TermCriteria kKltStop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);

std::vector<cv::Mat> Pyramid(const cv::Mat& image, const FeatureTrackerConfig& c) {
  std::vector<cv::Mat> pyramid;
  cv::buildOpticalFlowPyramid(image, pyramid, cv::Size(c.klt_window_px, c.klt_window_px), c.klt_levels);
  return pyramid;
}

// Pixels between a KLT window's centre and the image edge when the window, bilinearly sampled,
// lies wholly inside the image. Closer to the edge OpenCV samples its reflected border, which
// does not move with the scene. (Measured on quick lab, this margin alone changed the yaw drift
// little, −3.4° → −3.2° over the run with vision dominant; the drift's cause was noise corners,
// see Detect.)
int WindowMargin(const FeatureTrackerConfig& c) { return c.klt_window_px / 2 + 1; }

bool Inside(const cv::Point2f& p, const cv::Size& size, float margin) {
  return p.x >= margin && p.y >= margin && p.x <= size.width - 1 - margin && p.y <= size.height - 1 - margin;
}

// KLT from `from` to `to` with a forward–backward check; ok[i] says which points survived.
std::vector<uchar> TrackChecked(const std::vector<cv::Mat>& from, const std::vector<cv::Mat>& to,
                                const std::vector<cv::Point2f>& p0, std::vector<cv::Point2f>* p1, int flags,
                                const FeatureTrackerConfig& c) {
  std::vector<uchar> ok(p0.size(), 0), back_ok;
  if (p0.empty()) return ok;
  std::vector<float> err;
  const cv::Size win(c.klt_window_px, c.klt_window_px);
  cv::calcOpticalFlowPyrLK(from, to, p0, *p1, ok, err, win, c.klt_levels, kKltStop, flags);
  std::vector<cv::Point2f> back = p0;
  cv::calcOpticalFlowPyrLK(to, from, *p1, back, back_ok, err, win, c.klt_levels, kKltStop,
                           cv::OPTFLOW_USE_INITIAL_FLOW);
  const cv::Size size = from[0].size();
  for (size_t i = 0; i < p0.size(); ++i) {
    const cv::Point2f d = back[i] - p0[i];
    ok[i] = ok[i] && back_ok[i] && Inside((*p1)[i], size, static_cast<float>(WindowMargin(c))) && d.dot(d) <= c.max_fb_error_px * c.max_fb_error_px;
  }
  return ok;
}

// log(I + 8) − G_σ * log(I + 8), as 128 + 200·(…) in 8 bits. Vignetting and exposure multiply
// the image by a smooth gain: in the log an added smooth term, which the blur subtraction
// removes (a linear ramp exactly), while the texture keeps its contrast. KLT assumes constant
// brightness; cos⁴ vignetting alone changes a point's grey level by ~1 % per pixel of image
// motion off axis, and the stereo pair sees each point at two field angles. The blur is taken
// at 1/4 resolution (two pyrDown, G_σ/4, bilinear back up; the smooth part loses nothing
// there): a full-resolution σ = 8 px Gaussian took 13 ms per 688×512 pair.
cv::Mat Normalize(const cv::Mat& grey, double sigma_px) {
  static const cv::Mat lut = [] {
    cv::Mat t(1, 256, CV_32F);
    for (int i = 0; i < 256; ++i) t.at<float>(i) = std::log(static_cast<float>(i) + 8.0f);
    return t;
  }();
  cv::Mat log_image, small, blurred, out;
  cv::LUT(grey, lut, log_image);
  const bool reduce = sigma_px >= 4.0 && grey.cols >= 64 && grey.rows >= 64;
  if (reduce) {
    cv::pyrDown(log_image, small);
    cv::pyrDown(small, small);
    cv::GaussianBlur(small, small, cv::Size(), sigma_px / 4.0, sigma_px / 4.0, cv::BORDER_REFLECT);
    cv::resize(small, blurred, grey.size(), 0, 0, cv::INTER_LINEAR);
  } else {
    cv::GaussianBlur(log_image, blurred, cv::Size(), sigma_px, sigma_px, cv::BORDER_REFLECT);
  }
  cv::Mat detail = log_image - blurred;
  detail.convertTo(out, CV_8U, 200.0, 128.0);
  return out;
}

}  // namespace

FeatureTracker::FeatureTracker(const FeatureTrackerConfig& config) : config_(config) {}

void FeatureTracker::Reset() {
  tracks_.clear();
  previous_pyramid_.clear();
  tracked_ = 0;
}

const std::vector<Track>& FeatureTracker::Process(const cv::Mat& left_in, const cv::Mat& right_in,
                                                  const cv::Matx33d* H_cur_prev) {
  // KLT assumes constant brightness, but auto exposure changes the gain from frame to frame and
  // vignetting from pixel to pixel. Normalised images (Normalize) remove both; without them,
  // both images are scaled so that the left mean stays at the first frame's.
  const double mean = std::max(1.0, cv::mean(left_in)[0]);
  if (previous_pyramid_.empty()) reference_mean_ = mean;
  cv::Mat left = left_in, right = right_in;
  if (config_.normalize_sigma_px > 0) {
    left = Normalize(left_in, config_.normalize_sigma_px);
    right = Normalize(right_in, config_.normalize_sigma_px);
  } else if (std::abs(mean - reference_mean_) > 0.5) {
    left_in.convertTo(left, CV_8U, reference_mean_ / mean);
    right_in.convertTo(right, CV_8U, reference_mean_ / mean);
  }
  std::vector<cv::Mat> pyramid = Pyramid(left, config_);
  if (previous_pyramid_.empty()) tracks_.clear();
  else TrackFromPrevious(pyramid, H_cur_prev);
  tracked_ = static_cast<int>(tracks_.size());
  Detect(left);
  MatchRight(pyramid, right);
  previous_pyramid_ = std::move(pyramid);
  return tracks_;
}

void FeatureTracker::TrackFromPrevious(const std::vector<cv::Mat>& pyramid, const cv::Matx33d* H_cur_prev) {
  // The predicted positions (previous ones without a gyro prediction) start KLT and, for the
  // survivors, measure the parallax RANSAC needs.
  std::vector<cv::Point2f> p0, predicted;
  for (const Track& t : tracks_) {
    p0.push_back(t.left);
    cv::Point2f guess = t.left;
    if (H_cur_prev) {
      const cv::Vec3d h = (*H_cur_prev) * cv::Vec3d(t.left.x, t.left.y, 1.0);
      if (h[2] > 1e-6) guess = cv::Point2f(static_cast<float>(h[0] / h[2]), static_cast<float>(h[1] / h[2]));
    }
    predicted.push_back(guess);
  }
  std::vector<cv::Point2f> p1 = predicted;
  const std::vector<uchar> ok = TrackChecked(previous_pyramid_, pyramid, p0, &p1, cv::OPTFLOW_USE_INITIAL_FLOW, config_);
  std::vector<Track> kept;
  std::vector<cv::Point2f> previous, kept_predicted;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    if (!ok[i]) continue;
    Track t = tracks_[i];
    t.left = p1[i];
    t.has_right = false;
    ++t.age;
    kept.push_back(t);
    previous.push_back(p0[i]);
    kept_predicted.push_back(predicted[i]);
  }
  tracks_ = std::move(kept);
  // RANSAC tests the parallax left after the predicted rotation: a pure rotation (a turn in
  // place) has none, and its fundamental matrix is degenerate.
  RejectWithRansac(previous, kept_predicted);
}

void FeatureTracker::RejectWithRansac(const std::vector<cv::Point2f>& previous, const std::vector<cv::Point2f>& predicted) {
  if (tracks_.size() < 8) return;
  std::vector<cv::Point2f> current;
  std::vector<double> parallax2;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    current.push_back(tracks_[i].left);
    const cv::Point2f d = tracks_[i].left - predicted[i];
    parallax2.push_back(d.dot(d));
  }
  // Without parallax the fundamental matrix is undetermined: nothing to reject. The median
  // parallax decides, so that a few bad tracks do not switch RANSAC on.
  std::nth_element(parallax2.begin(), parallax2.begin() + parallax2.size() / 2, parallax2.end());
  if (parallax2[parallax2.size() / 2] < 4.0 * config_.ransac_threshold_px * config_.ransac_threshold_px) return;
  std::vector<uchar> inlier;
  cv::setRNGSeed(0);
  const cv::Mat F = cv::findFundamentalMat(previous, current, cv::FM_RANSAC, config_.ransac_threshold_px, 0.99, 200, inlier);
  if (F.empty() || inlier.size() != tracks_.size()) return;
  std::vector<Track> kept;
  for (size_t i = 0; i < tracks_.size(); ++i)
    if (inlier[i]) kept.push_back(tracks_[i]);
  tracks_ = std::move(kept);
}

void FeatureTracker::Detect(const cv::Mat& left) {
  const int missing = config_.max_features - static_cast<int>(tracks_.size());
  if (missing <= 0) return;
  cv::Mat mask(left.size(), CV_8UC1, cv::Scalar(0));
  const int margin = WindowMargin(config_);
  if (left.cols <= 2 * margin || left.rows <= 2 * margin) return;
  mask(cv::Rect(margin, margin, left.cols - 2 * margin, left.rows - 2 * margin)).setTo(255);
  for (const Track& t : tracks_) cv::circle(mask, t.left, static_cast<int>(config_.min_distance_px), cv::Scalar(0), -1);
  const int cells = config_.grid_cols * config_.grid_rows;
  const int per_cell = std::max(1, (config_.max_features + cells - 1) / cells);
  const int cw = left.cols / config_.grid_cols, ch = left.rows / config_.grid_rows;
  std::vector<int> in_cell(cells, 0);
  for (const Track& t : tracks_) {
    const int cx = std::min(config_.grid_cols - 1, static_cast<int>(t.left.x) / std::max(1, cw));
    const int cy = std::min(config_.grid_rows - 1, static_cast<int>(t.left.y) / std::max(1, ch));
    ++in_cell[cy * config_.grid_cols + cx];
  }
  // One quality threshold for the whole image. Relative to each cell's best corner, a cell of
  // blank wall or sky gave corners of sensor noise, whose KLT followed the start guess.
  cv::Mat eig;
  cv::cornerMinEigenVal(left, eig, kCornerBlock);
  double best = 0.0;
  cv::minMaxLoc(eig, nullptr, &best);
  const double threshold = config_.quality_level * best;
  for (int gy = 0; gy < config_.grid_rows; ++gy) {
    for (int gx = 0; gx < config_.grid_cols; ++gx) {
      const int want = per_cell - in_cell[gy * config_.grid_cols + gx];
      if (want <= 0) continue;
      const cv::Rect cell(gx * cw, gy * ch, gx == config_.grid_cols - 1 ? left.cols - gx * cw : cw,
                          gy == config_.grid_rows - 1 ? left.rows - gy * ch : ch);
      double cell_best = 0.0;
      cv::minMaxLoc(eig(cell), nullptr, &cell_best, nullptr, nullptr, mask(cell));
      if (!(cell_best > threshold)) continue;
      std::vector<cv::Point2f> corners;
      cv::goodFeaturesToTrack(left(cell), corners, want, threshold / cell_best, config_.min_distance_px, mask(cell),
                              kCornerBlock);
      for (const auto& c : corners) {
        Track t;
        t.id = next_id_++;
        t.left = c + cv::Point2f(static_cast<float>(cell.x), static_cast<float>(cell.y));
        tracks_.push_back(t);
      }
    }
  }
}

void FeatureTracker::MatchRight(const std::vector<cv::Mat>& left_pyramid, const cv::Mat& right) {
  if (tracks_.empty()) return;
  const std::vector<cv::Mat> right_pyramid = Pyramid(right, config_);
  std::vector<cv::Point2f> p0, p1;
  for (const Track& t : tracks_) p0.push_back(t.left);
  p1 = p0;
  const std::vector<uchar> ok = TrackChecked(left_pyramid, right_pyramid, p0, &p1, cv::OPTFLOW_USE_INITIAL_FLOW, config_);
  for (size_t i = 0; i < tracks_.size(); ++i) {
    const double disparity = p0[i].x - p1[i].x;
    tracks_[i].has_right = ok[i] && std::abs(p1[i].y - p0[i].y) <= config_.max_stereo_dy_px &&
                           disparity >= config_.min_disparity_px;
    tracks_[i].right = p1[i];
  }
}

}  // namespace regolith::slam::vio
