#pragma once
// Stereo depth (DESIGN.md §4 slam/frontend): OpenCV semi-global matching (Hirschmüller 2008)
// on a rectified pair -> disparity [px] -> depth z = f·b/d [m] -> a grey-coloured cloud in the
// left camera frame (OpenCV: x right, y down, z forward). Depth error grows with z²
// (σ_z = z²·σ_d / (f·b)), so the cloud ends where σ_z passes a bound, which gives each rig its own
// range; pixels without texture (sky, flat shadow) get no disparity at all.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <opencv2/core.hpp>
#include <string>

#include "slam/common/config_fields.h"
#include "slam/common/types.h"

namespace regolith::slam {

/// PointXYZRGB with r = g = b = left-image grey value: CSHOT colour needs RGB later.
using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

struct StereoDepthConfig {
  int min_disparity_px = 0;      ///< smallest disparity searched [px]
  int num_disparities_px = 64;   ///< search range [px], multiple of 16 (64 → z ≥ 0.82 m at f·b = 52 px·m)
  int block_size_px = 5;         ///< matching window side [px], odd, 1..11
  int p1 = 8;                    ///< SGM penalty for |Δd| = 1, multiplied by block_size² [grey²]
  int p2 = 32;                   ///< SGM penalty for |Δd| > 1, multiplied by block_size² [grey²]
  int uniqueness_ratio_pct = 10; ///< best cost must beat the 2nd best by this margin [%]
  int speckle_window_px = 100;   ///< regions smaller than this are speckles and removed [px²]
  int speckle_range_px = 2;      ///< max disparity variation inside one region [px]
  int disp12_max_diff_px = 1;    ///< left-right consistency tolerance [px], < 0 disables
  int pre_filter_cap = 31;       ///< clip of the x-derivative prefilter [grey]
  bool full_dp = false;          ///< 8 paths (slow) instead of the 3-way parallel variant
  double min_range_m = 0.3;      ///< nearer depths are dropped from the cloud [m]
  double max_range_m = 20.0;     ///< hard cap on cloud depth (z) [m]; the σ_z bound below usually binds first
  double disparity_sigma_px = 0.25;  ///< 1σ SGM disparity error [px], for σ_z = z²·σ_d/(f·b)
  double max_depth_sigma_m = 0.15;   ///< cloud points need an expected depth error σ_z below this [m]
  double min_texture_grey = 0.75;    ///< no disparity where the mean |∂I/∂u| over the block is below this [grey/px]
  int cloud_stride_px = 2;       ///< take every n-th pixel in u and v for the cloud [px]
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Num("min_disparity_px", min_disparity_px, "px", Bound::NonNegative(), "smallest disparity searched");
    v.Num("num_disparities_px", num_disparities_px, "px", Bound::Closed(16, 512), "disparity search range, a multiple of 16");
    v.Num("block_size_px", block_size_px, "px", Bound::Closed(1, 11), "matching window side, odd");
    v.Num("p1", p1, "grey²", Bound::Closed(1, 1e6), "SGM penalty for |Δd| = 1, times block_size²");
    v.Num("p2", p2, "grey²", Bound::Closed(1, 1e6), "SGM penalty for |Δd| > 1, times block_size², > p1");
    v.Num("uniqueness_ratio_pct", uniqueness_ratio_pct, "%", Bound::Closed(0, 100), "best cost must beat the 2nd best by this margin");
    v.Num("speckle_window_px", speckle_window_px, "px²", Bound::NonNegative(), "regions smaller than this are speckles and removed");
    v.Num("speckle_range_px", speckle_range_px, "px", Bound::NonNegative(), "max disparity variation inside one region");
    v.Num("disp12_max_diff_px", disp12_max_diff_px, "px", Bound::Any(), "left-right consistency tolerance, < 0 disables");
    v.Num("pre_filter_cap", pre_filter_cap, "grey", Bound::Closed(1, 63), "clip of the x-derivative prefilter");
    v.Flag("full_dp", full_dp, "8 paths (slow) instead of the 3-way parallel variant");
    v.Num("min_range_m", min_range_m, "m", Bound::NonNegative(), "nearer depths are dropped from the cloud");
    v.Num("max_range_m", max_range_m, "m", Bound::Positive(), "hard cap on cloud depth (z), > min_range_m; the σ_z bound usually binds first");
    v.Num("cloud_stride_px", cloud_stride_px, "px", Bound::Closed(1, 64), "take every n-th pixel in u and v for the cloud");
    v.Num("disparity_sigma_px", disparity_sigma_px, "px", Bound::Positive(), "1σ SGM disparity error, for σ_z = z²·σ_d/(f·b)");
    v.Num("max_depth_sigma_m", max_depth_sigma_m, "m", Bound::Positive(), "cloud points need an expected depth error σ_z below this");
    v.Num("min_texture_grey", min_texture_grey, "grey/px", Bound::NonNegative(), "no disparity where the mean |∂I/∂u| over the block is below this (0 disables)");
  }
  bool IsValid(std::string* why) const;  ///< = config::Validate + odd block, multiple of 16, p1 < p2, ranges
};

/// Result of the depth stage for one frame; every image is in the left rectified camera.
struct DepthFrame {
  int64_t t_ns = 0;
  cv::Mat left;          ///< CV_8UC1 left image (shared with the input frame)
  cv::Mat disparity_px;  ///< CV_32F [px], subpixel; ≤ 0 where there is no match
  Cloud::Ptr cloud_cam;  ///< points in the left camera frame [m]
};

/// Semi-global matching with OpenCV's speckle filter, left-right check (disp12_max_diff_px) and
/// uniqueness ratio, then the texture mask; returns CV_32F disparity [px] with 1/16 px subpixel
/// resolution (parabola fit in SGBM), invalid pixels (no match, no texture) set to -1.
/// Throws std::invalid_argument on empty or mismatched images or an invalid config.
cv::Mat ComputeDisparity(const cv::Mat& left, const cv::Mat& right, const StereoDepthConfig& config);

/// z = f·b/d [m] (CV_32F), 0 where the disparity is invalid (d ≤ 0).
cv::Mat DisparityToDepth(const cv::Mat& disparity_px, const StereoCalibration& calib);

/// Expected 1σ depth error of stereo at depth z: σ_z = z²·σ_d/(f·b) [m].
double DepthSigma(double z_m, const StereoCalibration& calib, const StereoDepthConfig& config);
/// Farthest depth the cloud keeps: min(max_range_m, the z where σ_z = max_depth_sigma_m) [m].
double CloudMaxRange(const StereoCalibration& calib, const StereoDepthConfig& config);
/// CV_8UC1, 255 where the left image has texture to match: the mean |∂I/∂u| (central difference)
/// over the block_size_px window is at least min_texture_grey. Sky and flat shadow fail it.
cv::Mat TextureMask(const cv::Mat& left, const StereoDepthConfig& config);
/// Empty if the config can run on images of this calibration, else the reason (one line), e.g.
/// num_disparities_px + min_disparity_px must stay below the image width.
std::string ConfigFitsCalibration(const StereoDepthConfig& config, const StereoCalibration& calib);

/// Back-projects every `cloud_stride_px`-th pixel with min_range ≤ z ≤ CloudMaxRange into the left
/// camera frame, coloured with the grey value of `left` (CV_8UC1, same size as depth).
Cloud::Ptr DepthToCloud(const cv::Mat& depth_m, const cv::Mat& left, const StereoCalibration& calib,
                        const StereoDepthConfig& config);

/// The whole stage: disparity, depth and cloud for one frame.
DepthFrame ComputeDepthFrame(const StereoFrame& frame, const StereoCalibration& calib,
                             const StereoDepthConfig& config);

/// Back-projects pixel (u, v) with disparity d > 0 to the left camera frame [m].
Eigen::Vector3d BackProject(double u, double v, double disparity_px, const StereoCalibration& calib);

}  // namespace regolith::slam
