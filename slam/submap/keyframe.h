#pragma once
// Visual keyframes of a submap (DESIGN.md §4 slam/submap, paper §III): ORB features bucketed
// over an image grid so they cover the whole view, each with a 3D point in the camera frame
// from the SGM disparity where there is one, and the keyframe pose in its submap.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <optional>
#include <string>
#include <vector>

#include "slam/common/config_fields.h"
#include "slam/common/types.h"

namespace regolith::slam {

struct KeyframeConfig {
  int grid_cols = 8;              ///< bucketing grid columns [cells]
  int grid_rows = 6;              ///< bucketing grid rows [cells]
  int max_per_cell = 30;          ///< cap of features per cell [features]
  int max_features = 1000;        ///< total cap, filled round-robin over the cells [features]
  int detect_features = 4000;     ///< ORB candidates before bucketing [features]
  int fast_threshold = 12;        ///< FAST intensity threshold [grey levels]
  int pyramid_levels = 8;         ///< ORB pyramid levels [-]
  double pyramid_scale = 1.2;     ///< ORB pyramid scale factor [-]
  double min_depth_m = 0.3;       ///< features nearer than this get no 3D point [m]
  double max_depth_m = 6.0;       ///< features farther than this get no 3D point [m]
  double image_scale = 1.0;       ///< scale of the stored left image (features stay at full scale) [-]
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Num("grid_cols", grid_cols, "cells", Bound::Closed(1, 64), "bucketing grid columns");
    v.Num("grid_rows", grid_rows, "cells", Bound::Closed(1, 64), "bucketing grid rows");
    v.Num("max_per_cell", max_per_cell, "features", Bound::Closed(1, 100000), "cap of features per cell");
    v.Num("max_features", max_features, "features", Bound::Closed(1, 100000), "total cap, filled round-robin over the cells");
    v.Num("detect_features", detect_features, "features", Bound::Closed(1, 100000), "ORB candidates before bucketing, >= max_features");
    v.Num("fast_threshold", fast_threshold, "grey", Bound::Closed(1, 255), "FAST intensity threshold");
    v.Num("pyramid_levels", pyramid_levels, "-", Bound::Closed(1, 16), "ORB pyramid levels");
    v.Num("pyramid_scale", pyramid_scale, "-", Bound::OpenClosed(1, 4), "ORB pyramid scale factor");
    v.Num("min_depth_m", min_depth_m, "m", Bound::NonNegative(), "features nearer than this get no 3D point");
    v.Num("max_depth_m", max_depth_m, "m", Bound::Positive(), "features farther than this get no 3D point, > min_depth_m");
    v.Num("image_scale", image_scale, "-", Bound::OpenClosed(0, 1), "scale of the stored left image (features stay at full scale)");
  }
  bool IsValid(std::string* why) const;  ///< = config::Validate + detect >= max features, depth range
};

struct Keyframe {
  int id = -1;                    ///< global keyframe id, increasing
  int submap_id = -1;             ///< the submap it belongs to
  int64_t t_ns = 0;               ///< image time [ns]
  /// Left camera pose in the submap frame ("kf" = the keyframe's left camera frame).
  Eigen::Isometry3d T_submap_kf = Eigen::Isometry3d::Identity();
  /// Σ of ξ in T_submap_kf·Exp(ξ) [rotation, translation] (se3.h), relative to the submap origin.
  Matrix6d cov_submap_kf = Matrix6d::Zero();
  cv::Mat image;                  ///< CV_8UC1 left image, scaled by image_scale
  double image_scale = 1.0;       ///< image pixel = full-resolution pixel · image_scale
  /// Rectified left intrinsics the keypoints and p_cam refer to [px] (loop matching reprojects with it).
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  std::vector<cv::KeyPoint> keypoints;  ///< full-resolution pixel coordinates
  cv::Mat descriptors;            ///< CV_8U, one 256-bit (32-byte) ORB row per keypoint
  std::vector<std::optional<Eigen::Vector3d>> p_cam;  ///< 3D point per keypoint [m], if depth
  /// Stereo baseline of the disparities p_cam came from [m]; 0 = unknown (depths taken as exact).
  double baseline_m = 0.0;
  int NumWithDepth() const;
};

/// ORB keypoints bucketed over the grid (strongest first in each cell, round-robin over the
/// cells up to max_features), their descriptors and a 3D point from `disparity_px` (CV_32F,
/// ≤ 0 = none), interpolated bilinearly on one surface. Fills keypoints, descriptors, p_cam
/// and image of `kf`.
void ExtractKeyframeFeatures(const cv::Mat& left, const cv::Mat& disparity_px,
                             const StereoCalibration& calib, const KeyframeConfig& config,
                             Keyframe* kf);

}  // namespace regolith::slam
