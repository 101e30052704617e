#include "tools/regolith/render_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "sim/motion/trajectory.h"
#include "sim/export/depth_exr.h"

namespace regolith::tools {

Eigen::Isometry3d BodyOnGround(const terrain::Terrain& terrain, double x, double y, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // The body origin stands body_height_m above the ground, as in `regolith simulate` (the
  // trajectory's default), so that the same (x, y, yaw) gives the same camera height in both.
  const double body_height_m = sim::PathConfig{}.body_height_m;
  T.translation() = Eigen::Vector3d(x, y, terrain.GroundHeight(x, y) + body_height_m);
  return T;
}

void PrepareWritableFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot create output folder " + dir + (ec ? ": " + ec.message() : ""));
  const std::filesystem::path probe = std::filesystem::path(dir) / ".regolith_write_test";
  std::ofstream f(probe);
  if (!f) throw std::runtime_error("output folder " + dir + " is not writable");
  f.close();
  std::filesystem::remove(probe, ec);
}

namespace {

void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path.string() + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write " + path.string());
}

void WriteMatrix(std::ostream& out, const char* name, const Eigen::Matrix4d& M) {
  out << name << ":\n";
  for (int r = 0; r < 4; ++r)
    out << "  - [" << M(r, 0) << ", " << M(r, 1) << ", " << M(r, 2) << ", " << M(r, 3) << "]\n";
}


// Left | right | depth side by side for a quick look: inverse depth through the turbo colour
// map (near = warm), sky black.
cv::Mat MakePreview(const sim::StereoPair& pair) {
  const cv::Mat& z = pair.left.depth;
  cv::Mat inverse(z.size(), CV_8UC1, cv::Scalar(0));
  constexpr float kNearM = 1.0f;  // 1/z is scaled so that z = 1 m maps to full scale
  for (int v = 0; v < z.rows; ++v) {
    for (int u = 0; u < z.cols; ++u) {
      const float d = z.at<float>(v, u);
      if (d > 0.f) inverse.at<uint8_t>(v, u) = cv::saturate_cast<uint8_t>(255.f * std::min(1.f, kNearM / d));
    }
  }
  cv::Mat depth_color, left, right, preview;
  cv::applyColorMap(inverse, depth_color, cv::COLORMAP_TURBO);
  depth_color.setTo(cv::Scalar::all(0), z <= 0.f);
  cv::cvtColor(pair.left.image, left, cv::COLOR_GRAY2BGR);
  cv::cvtColor(pair.right.image, right, cv::COLOR_GRAY2BGR);
  cv::hconcat(std::vector<cv::Mat>{left, right, depth_color}, preview);
  return preview;
}
}  // namespace

void WriteStereoPair(const std::string& dir, const sim::StereoPair& pair, const sim::StereoRigConfig& rig) {
  const std::filesystem::path out(dir);
  WritePng(out / "left.png", pair.left.image);
  WritePng(out / "right.png", pair.right.image);
  WritePng(out / "semantic.png", pair.left.semantic);  // raw ids: 0 sky, 1 ground, 2 rock, 3 wall
  sim::WriteDepthExr((out / "depth.exr").string(), pair.left.depth);  // the dataset's depth format
  WritePng(out / "preview.png", MakePreview(pair));
  const sim::PinholeCamera cam = rig.Camera();
  const std::filesystem::path yaml = out / "camera.yaml";
  std::ofstream f(yaml);
  if (!f) throw std::runtime_error("cannot write " + yaml.string());
  f << std::setprecision(12);
  f << "# Rectified stereo pair; OpenCV camera frame (x right, y down, z forward); world x east, y north, z up.\n"
    << "width: " << cam.width << "\nheight: " << cam.height << "\nfx: " << cam.fx << "\nfy: " << cam.fy
    << "\ncx: " << cam.cx << "\ncy: " << cam.cy << "\nbaseline: " << rig.baseline_m
    << "\ndistortion: [" << cam.k1 << ", " << cam.k2 << ", " << cam.p1 << ", " << cam.p2 << "]  # k1 k2 p1 p2\n"
    << "depth: {file: depth.exr, channel: Z, kind: z-depth, unit: m, no_hit: 0}\n"
    << "semantic: {file: semantic.png, ids: {0: sky, 1: ground, 2: rock, 3: wall}}\n";
  WriteMatrix(f, "T_world_left", pair.T_world_left.matrix());
  WriteMatrix(f, "T_world_right", pair.T_world_right.matrix());
  if (!f) throw std::runtime_error("cannot write " + yaml.string());
}

}  // namespace regolith::tools
