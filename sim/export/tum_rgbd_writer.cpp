#include "sim/export/tum_rgbd_writer.h"

#include <opencv2/imgcodecs.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "sim/export/ground_truth.h"

namespace regolith::sim {
namespace {

std::ofstream OpenList(const std::string& path, const std::string& what) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "# " << what << "\n# written by regolith simulate\n# timestamp filename\n";
  return out;
}

void WritePng(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image, {cv::IMWRITE_PNG_COMPRESSION, 1})) throw std::runtime_error(path + ": cannot write PNG");
}

std::string OrbSlam2RgbdSettings(const StereoRigConfig& rig, double rate_hz) {
  const PinholeCamera k = rig.Camera();
  std::ostringstream s;
  s << "%YAML:1.0\n"
    << "# ORB-SLAM2 RGB-D settings of this dataset (regolith simulate --rgbd-depth); the camera is the\n"
    << "# rectified left camera, depth/ is z-depth x 5000.\n"
    << "Camera.fx: " << FormatExact(k.fx) << "\nCamera.fy: " << FormatExact(k.fy) << "\n"
    << "Camera.cx: " << FormatExact(k.cx) << "\nCamera.cy: " << FormatExact(k.cy) << "\n"
    << "Camera.k1: 0.0\nCamera.k2: 0.0\nCamera.p1: 0.0\nCamera.p2: 0.0\n"
    << "Camera.width: " << k.width << "\nCamera.height: " << k.height << "\n"
    << "Camera.fps: " << std::max(1LL, std::llround(rate_hz)) << "\n"
    << "Camera.bf: " << FormatExact(k.fx * rig.baseline_m) << "\n"
    << "Camera.RGB: 1\nThDepth: 40.0\nDepthMapFactor: " << FormatExact(kTumDepthPerMetre) << "\n"
    << "ORBextractor.nFeatures: 1000\nORBextractor.scaleFactor: 1.2\nORBextractor.nLevels: 8\n"
    << "ORBextractor.iniThFAST: 20\nORBextractor.minThFAST: 7\n";
  return s.str();
}

}  // namespace

cv::Mat TumDepthImage(const cv::Mat& depth_m) {
  if (depth_m.empty() || depth_m.type() != CV_32FC1) throw std::invalid_argument("TumDepthImage: expected CV_32FC1 depth");
  cv::Mat out(depth_m.size(), CV_16UC1);
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* z = depth_m.ptr<float>(v);
    uint16_t* d = out.ptr<uint16_t>(v);
    for (int u = 0; u < depth_m.cols; ++u) {
      const double scaled = std::isfinite(z[u]) && z[u] > 0.0f ? std::round(z[u] * kTumDepthPerMetre) : 0.0;
      d[u] = scaled <= 65535.0 ? static_cast<uint16_t>(scaled) : 0;
    }
  }
  return out;
}

TumRgbdWriter::TumRgbdWriter(const std::string& dir, const StereoRigConfig& rig, double rate_hz) : dir_(dir) {
  if (rig.Camera().HasDistortion()) {
    throw std::invalid_argument(dir + ": the TUM RGB-D layout has no distortion model; this rig is distorted");
  }
  for (const char* sub : {"rgb", "depth"}) {
    std::error_code ec;
    std::filesystem::create_directories(dir + "/" + sub, ec);
    if (ec) throw std::runtime_error(dir + "/" + sub + ": cannot create (" + ec.message() + ")");
  }
  rgb_txt_ = OpenList(dir + "/rgb.txt", "grey images (the left camera)");
  depth_txt_ = OpenList(dir + "/depth.txt", "depth maps (z-depth x 5000, 16-bit)");
  associations_txt_.open(dir + "/associations.txt");
  if (!associations_txt_) throw std::runtime_error(dir + "/associations.txt: cannot open for writing");
  std::ofstream settings(dir + "/orbslam2_rgbd.yaml");
  if (!(settings << OrbSlam2RgbdSettings(rig, rate_hz))) throw std::runtime_error(dir + "/orbslam2_rgbd.yaml: cannot write");
}

void TumRgbdWriter::AddFrame(int64_t t_ns, const cv::Mat& left, const cv::Mat& depth_m,
                             const Eigen::Isometry3d& T_world_left) {
  if (left.empty() || left.type() != CV_8UC1 || left.size() != depth_m.size()) {
    throw std::invalid_argument(dir_ + ": a frame needs a CV_8UC1 image and a depth map of the same size");
  }
  const std::string t = SecondsText(t_ns);
  const std::string rgb = "rgb/" + t + ".png", depth = "depth/" + t + ".png";
  WritePng(dir_ + "/" + rgb, left);
  WritePng(dir_ + "/" + depth, TumDepthImage(depth_m));
  rgb_txt_ << t << ' ' << rgb << '\n';
  depth_txt_ << t << ' ' << depth << '\n';
  associations_txt_ << t << ' ' << rgb << ' ' << t << ' ' << depth << '\n';
  for (std::ofstream* list : {&rgb_txt_, &depth_txt_, &associations_txt_}) {
    list->flush();
    if (!*list) throw std::runtime_error(dir_ + ": writing the image lists failed");
  }
  t_ns_.push_back(t_ns);
  T_world_left_.push_back(T_world_left);
}

void TumRgbdWriter::WriteGroundTruth() const { WriteTumTrajectory(dir_ + "/groundtruth.txt", t_ns_, T_world_left_); }

}  // namespace regolith::sim
