#pragma once
// Test helper: an exact stereo pair of a textured plane, without the renderer (tests/slam must
// not depend on sim/). The plane n·X = c (world frame) carries a smooth periodic texture in its
// own 2D coordinates; every pixel of each camera is mapped to the texture through its exact ray
// intersection with the plane and sampled by cv::remap, so left and right see the same surface
// and the ground-truth depth is exact.
#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "slam/common/types.h"

namespace regolith::slam::testing {

struct TexturedPlane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  ///< unit normal, world frame
  double c = 0.0;                                ///< plane offset n·X = c [m]
  double texel_m = 0.01;                         ///< texture pixel size on the plane [m]
  cv::Mat texture;                               ///< CV_32F, periodic
};

/// Gaussian blur of a periodic image (GaussianBlur has no BORDER_WRAP): pad by wrapping, crop.
inline cv::Mat PeriodicBlur(const cv::Mat& image, double sigma_px) {
  const int pad = static_cast<int>(std::ceil(4.0 * sigma_px));
  cv::Mat padded, blurred;
  cv::copyMakeBorder(image, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
  cv::GaussianBlur(padded, blurred, cv::Size(0, 0), sigma_px);
  return blurred(cv::Rect(pad, pad, image.cols, image.rows)).clone();
}

/// Smooth random texture: two blurred noise octaves (fine ≈ 1.5 texels, coarse ≈ 6 texels).
inline cv::Mat MakeTexture(int size_px, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat fine(size_px, size_px, CV_32F), coarse(size_px, size_px, CV_32F);
  rng.fill(fine, cv::RNG::UNIFORM, 0.0, 1.0);
  rng.fill(coarse, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::Mat tex = PeriodicBlur(fine, 1.5) + 0.7 * PeriodicBlur(coarse, 6.0);
  cv::normalize(tex, tex, 30.0, 225.0, cv::NORM_MINMAX);
  return tex;
}

struct PlaneView {
  cv::Mat image;    ///< CV_8UC1
  cv::Mat depth_m;  ///< CV_32F camera z [m], 0 where the ray misses the plane
};

/// Renders the plane seen from a pinhole camera at T_world_cam with intrinsics of `calib`.
inline PlaneView RenderPlane(const TexturedPlane& plane, const Eigen::Isometry3d& T_world_cam,
                             const StereoCalibration& calib, double noise_sigma = 0.0,
                             uint64_t noise_seed = 1) {
  const Eigen::Vector3d e1 = plane.n.unitOrthogonal(), e2 = plane.n.cross(e1);
  const Eigen::Vector3d X0 = plane.c * plane.n, o = T_world_cam.translation();
  const Eigen::Matrix3d R = T_world_cam.linear();
  cv::Mat map_x(calib.height, calib.width, CV_32F), map_y(calib.height, calib.width, CV_32F);
  PlaneView view;
  view.depth_m = cv::Mat::zeros(calib.height, calib.width, CV_32F);
  const double period = plane.texture.cols;
  for (int v = 0; v < calib.height; ++v) {
    for (int u = 0; u < calib.width; ++u) {
      const Eigen::Vector3d r_cam((u - calib.cx()) / calib.fx(), (v - calib.cy()) / calib.fy(), 1.0);
      const Eigen::Vector3d r = R * r_cam;
      const double denom = plane.n.dot(r);
      const double z = denom != 0.0 ? (plane.c - plane.n.dot(o)) / denom : -1.0;
      if (z <= 0.0) {
        map_x.at<float>(v, u) = map_y.at<float>(v, u) = 0.0f;
        continue;
      }
      const Eigen::Vector3d X = o + z * r - X0;
      // Reduce modulo the period here (float maps lose precision far from the origin).
      map_x.at<float>(v, u) = static_cast<float>(std::fmod(std::fmod(e1.dot(X) / plane.texel_m, period) + period, period));
      map_y.at<float>(v, u) = static_cast<float>(std::fmod(std::fmod(e2.dot(X) / plane.texel_m, period) + period, period));
      view.depth_m.at<float>(v, u) = static_cast<float>(z);
    }
  }
  cv::Mat grey;
  cv::remap(plane.texture, grey, map_x, map_y, cv::INTER_CUBIC, cv::BORDER_WRAP);
  if (noise_sigma > 0.0) {
    cv::Mat noise(grey.size(), CV_32F);
    cv::RNG(noise_seed).fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
    grey += noise;
  }
  grey.setTo(0.0f, view.depth_m <= 0.0f);
  grey.convertTo(view.image, CV_8U);
  return view;
}

/// DLR-like rectified rig (688×512, f = 580 px, b = 0.09 m) scaled by `scale`.
inline StereoCalibration MakeCalibration(double scale = 1.0) {
  StereoCalibration calib;
  calib.width = static_cast<int>(688 * scale);
  calib.height = static_cast<int>(512 * scale);
  calib.K << 580.0 * scale, 0.0, 0.5 * (calib.width - 1), 0.0, 580.0 * scale,
      0.5 * (calib.height - 1), 0.0, 0.0, 1.0;
  calib.baseline_m = 0.09;
  return calib;
}

/// Left and right views of a rectified rig whose left camera is at T_world_cam.
inline StereoFrame RenderStereo(const TexturedPlane& plane, const Eigen::Isometry3d& T_world_cam,
                                const StereoCalibration& calib, double noise_sigma,
                                uint64_t seed, cv::Mat* depth_left = nullptr) {
  Eigen::Isometry3d T_left_right = Eigen::Isometry3d::Identity();
  T_left_right.translation() = Eigen::Vector3d(calib.baseline_m, 0.0, 0.0);
  PlaneView left = RenderPlane(plane, T_world_cam, calib, noise_sigma, 2 * seed);
  PlaneView right = RenderPlane(plane, T_world_cam * T_left_right, calib, noise_sigma, 2 * seed + 1);
  if (depth_left) *depth_left = left.depth_m;
  StereoFrame frame;
  frame.left = left.image;
  frame.right = right.image;
  return frame;
}

}  // namespace regolith::slam::testing
