#include "slam/frontend/stereo_depth.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith::slam {
namespace {

void CheckCalibration(const StereoCalibration& calib, const char* where) {
  if (!(calib.fx() > 0.0 && calib.fy() > 0.0 && calib.baseline_m > 0.0)) {
    std::ostringstream os;
    os << where << ": calibration needs fx, fy, baseline_m > 0 (fx=" << calib.fx()
       << ", fy=" << calib.fy() << ", baseline_m=" << calib.baseline_m << ")";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

bool StereoDepthConfig::IsValid(std::string* why) const {
  using config::Fail;
  if (!config::Validate(*this, why)) return false;
  if (num_disparities_px % 16 != 0)
    return Fail(why, "num_disparities_px: " + std::to_string(num_disparities_px) + " must be a multiple of 16");
  if (block_size_px % 2 == 0)
    return Fail(why, "block_size_px: " + std::to_string(block_size_px) + " must be odd");
  if (p2 <= p1)
    return Fail(why, "p2: " + std::to_string(p2) + " must be > p1 (" + std::to_string(p1) + ")");
  if (!(max_range_m > min_range_m))
    return Fail(why, "max_range_m: " + config::ShortestText(max_range_m) + " must be > min_range_m (" +
                         config::ShortestText(min_range_m) + ")");
  return true;
}

cv::Mat ComputeDisparity(const cv::Mat& left, const cv::Mat& right, const StereoDepthConfig& config) {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument("ComputeDisparity: " + why);
  if (left.empty() || right.empty() || left.size() != right.size() || left.type() != CV_8UC1 ||
      right.type() != CV_8UC1) {
    std::ostringstream os;
    os << "ComputeDisparity: need two non-empty CV_8UC1 images of equal size, got " << left.cols
       << "x" << left.rows << " type " << left.type() << " and " << right.cols << "x" << right.rows
       << " type " << right.type();
    throw std::invalid_argument(os.str());
  }
  const int area = config.block_size_px * config.block_size_px;  // OpenCV's P1/P2 scaling
  const int mode = config.full_dp ? cv::StereoSGBM::MODE_HH : cv::StereoSGBM::MODE_SGBM_3WAY;
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(
      config.min_disparity_px, config.num_disparities_px, config.block_size_px, config.p1 * area,
      config.p2 * area, config.disp12_max_diff_px, config.pre_filter_cap,
      config.uniqueness_ratio_pct, config.speckle_window_px, config.speckle_range_px, mode);
  cv::Mat disparity_fixed;  // CV_16S, 4 fractional bits
  try {
    sgbm->compute(left, right, disparity_fixed);
  } catch (const cv::Exception& e) {  // no OpenCV exception leaves the stage
    throw std::invalid_argument("ComputeDisparity: StereoSGBM failed on " + std::to_string(left.cols) + "x" +
                                std::to_string(left.rows) + " images: " + e.err + " (" + e.func + ")");
  }
  cv::Mat disparity_px;
  disparity_fixed.convertTo(disparity_px, CV_32F, 1.0 / cv::StereoMatcher::DISP_SCALE);
  // SGBM marks unmatched pixels and removed speckles with (min_disparity - 1).
  disparity_px.setTo(-1.0f, disparity_px < static_cast<float>(config.min_disparity_px));
  if (config.min_texture_grey > 0.0) disparity_px.setTo(-1.0f, TextureMask(left, config) == 0);
  return disparity_px;
}

cv::Mat DisparityToDepth(const cv::Mat& disparity_px, const StereoCalibration& calib) {
  CheckCalibration(calib, "DisparityToDepth");
  if (disparity_px.type() != CV_32F)
    throw std::invalid_argument("DisparityToDepth: disparity must be CV_32F, got type " +
                                std::to_string(disparity_px.type()));
  const float fb = static_cast<float>(calib.fx() * calib.baseline_m);
  cv::Mat depth_m(disparity_px.size(), CV_32F);
  for (int v = 0; v < disparity_px.rows; ++v) {
    const float* d = disparity_px.ptr<float>(v);
    float* z = depth_m.ptr<float>(v);
    for (int u = 0; u < disparity_px.cols; ++u) z[u] = d[u] > 0.0f ? fb / d[u] : 0.0f;
  }
  return depth_m;
}

double DepthSigma(double z_m, const StereoCalibration& calib, const StereoDepthConfig& config) {
  return z_m * z_m * config.disparity_sigma_px / (calib.fx() * calib.baseline_m);
}

double CloudMaxRange(const StereoCalibration& calib, const StereoDepthConfig& config) {
  // σ_z = z²·σ_d/(f·b) ≤ σ_max  ⇔  z ≤ √(σ_max·f·b/σ_d)
  const double z_sigma = std::sqrt(config.max_depth_sigma_m * calib.fx() * calib.baseline_m / config.disparity_sigma_px);
  return std::min(config.max_range_m, z_sigma);
}

cv::Mat TextureMask(const cv::Mat& left, const StereoDepthConfig& config) {
  if (left.empty() || left.type() != CV_8UC1)
    throw std::invalid_argument("TextureMask: need a non-empty CV_8UC1 image, got type " + std::to_string(left.type()));
  // |∂I/∂u| by the central difference, the direction SGM matches along, averaged over the block.
  cv::Mat gradient;
  cv::Sobel(left, gradient, CV_32F, 1, 0, 1, 0.5);
  gradient = cv::abs(gradient);
  cv::Mat mean;
  cv::boxFilter(gradient, mean, CV_32F, cv::Size(config.block_size_px, config.block_size_px));
  return mean >= static_cast<float>(config.min_texture_grey);
}

std::string ConfigFitsCalibration(const StereoDepthConfig& config, const StereoCalibration& calib) {
  const int searched = config.min_disparity_px + config.num_disparities_px;
  if (searched >= calib.width) {
    return "stereo depth: min_disparity_px + num_disparities_px = " + std::to_string(searched) +
           " must be below the image width " + std::to_string(calib.width) + " px";
  }
  if (config.block_size_px >= std::min(calib.width, calib.height)) {
    return "stereo depth: block_size_px " + std::to_string(config.block_size_px) + " must be below the image size " +
           std::to_string(calib.width) + "x" + std::to_string(calib.height) + " px";
  }
  return "";
}

Cloud::Ptr DepthToCloud(const cv::Mat& depth_m, const cv::Mat& left, const StereoCalibration& calib,
                        const StereoDepthConfig& config) {
  CheckCalibration(calib, "DepthToCloud");
  if (depth_m.type() != CV_32F || left.type() != CV_8UC1 || depth_m.size() != left.size())
    throw std::invalid_argument("DepthToCloud: need CV_32F depth and CV_8UC1 image of equal size");
  const int stride = config.cloud_stride_px;
  const float max_range_m = static_cast<float>(CloudMaxRange(calib, config));
  const double inv_fx = 1.0 / calib.fx(), inv_fy = 1.0 / calib.fy();
  auto cloud = std::make_shared<Cloud>();
  cloud->reserve(static_cast<size_t>(depth_m.rows / stride + 1) * (depth_m.cols / stride + 1));
  for (int v = 0; v < depth_m.rows; v += stride) {
    const float* z = depth_m.ptr<float>(v);
    const uint8_t* grey = left.ptr<uint8_t>(v);
    for (int u = 0; u < depth_m.cols; u += stride) {
      if (!(z[u] > 0.f && z[u] >= config.min_range_m && z[u] <= max_range_m)) continue;  // 0 = no depth
      pcl::PointXYZRGB p;
      p.x = static_cast<float>((u - calib.cx()) * inv_fx * z[u]);
      p.y = static_cast<float>((v - calib.cy()) * inv_fy * z[u]);
      p.z = z[u];
      p.r = p.g = p.b = grey[u];
      cloud->push_back(p);
    }
  }
  return cloud;
}

DepthFrame ComputeDepthFrame(const StereoFrame& frame, const StereoCalibration& calib,
                             const StereoDepthConfig& config) {
  DepthFrame out;
  out.t_ns = frame.t_ns;
  out.left = frame.left;
  out.disparity_px = ComputeDisparity(frame.left, frame.right, config);
  out.cloud_cam = DepthToCloud(DisparityToDepth(out.disparity_px, calib), frame.left, calib, config);
  return out;
}

Eigen::Vector3d BackProject(double u, double v, double disparity_px, const StereoCalibration& calib) {
  const double z = calib.fx() * calib.baseline_m / disparity_px;
  return {(u - calib.cx()) * z / calib.fx(), (v - calib.cy()) * z / calib.fy(), z};
}

}  // namespace regolith::slam
