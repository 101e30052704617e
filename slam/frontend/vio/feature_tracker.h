#pragma once
// Stereo feature tracking for the VIO front end:
//  1. the tracks of the previous left image are followed into the new one by pyramidal KLT and
//     kept when the backward track returns within max_fb_error_px (forward–backward check);
//  2. outliers are removed by RANSAC on the fundamental matrix (cv::findFundamentalMat) of the
//     previous→current correspondences (skipped below 8 tracks, and when the median parallax
//     left after the gyro-predicted rotation is below 2 RANSAC thresholds: a pure rotation
//     makes F degenerate);
//  3. new Shi–Tomasi corners are detected per grid cell (bucketing), away from the surviving
//     tracks, until max_features;
//  4. every track is matched into the right image by KLT along the rectified row, with the
//     same forward–backward check, |Δy| ≤ max_stereo_dy_px and a disparity ≥ min_disparity_px.
// Before tracking both images are scaled to the first frame's mean grey level (gain
// compensation: auto exposure would break KLT's brightness constancy).
// Deterministic: the same images give the same tracks.
#include <opencv2/core.hpp>
#include <vector>

#include "slam/frontend/vio/vio_config.h"

namespace regolith::slam::vio {

struct Track {
  int64_t id = 0;           ///< unique over the tracker's life
  cv::Point2f left;         ///< [px]
  cv::Point2f right;        ///< [px], when has_right
  bool has_right = false;
  int age = 0;              ///< frames tracked before this one (0: new)
};

class FeatureTracker {
 public:
  explicit FeatureTracker(const FeatureTrackerConfig& config);
  /// Tracks into a new rectified pair (CV_8UC1). The first call, or the first after Reset, only
  /// detects. `H_cur_prev`, when given, maps a previous left pixel to its predicted position (the
  /// infinite homography K·R_cur_prev·K⁻¹ of the gyro-predicted rotation): KLT starts there, so
  /// that tracks survive fast turns.
  const std::vector<Track>& Process(const cv::Mat& left, const cv::Mat& right, const cv::Matx33d* H_cur_prev = nullptr);
  /// Forgets all tracks (after a tracking loss); ids keep increasing.
  void Reset();
  const std::vector<Track>& tracks() const { return tracks_; }
  int tracked_from_previous() const { return tracked_; }  ///< tracks that survived the last frame

 private:
  void TrackFromPrevious(const std::vector<cv::Mat>& pyramid, const cv::Matx33d* H_cur_prev);
  void RejectWithRansac(const std::vector<cv::Point2f>& previous, const std::vector<cv::Point2f>& predicted);
  void Detect(const cv::Mat& left);
  void MatchRight(const std::vector<cv::Mat>& left_pyramid, const cv::Mat& right);

  FeatureTrackerConfig config_;
  std::vector<cv::Mat> previous_pyramid_;
  std::vector<Track> tracks_;
  int64_t next_id_ = 0;
  int tracked_ = 0;
  double reference_mean_ = 0.0;  ///< left mean grey level the images are scaled to
};

}  // namespace regolith::slam::vio
