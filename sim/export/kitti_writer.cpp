#include "sim/export/kitti_writer.h"

#include "sim/export/ground_truth.h"

#include <opencv2/imgcodecs.hpp>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace regolith::sim {
namespace {

/// 12 values of a 3x4 matrix, row-major, in KITTI's "%e" style.
std::string Row12(const Eigen::Matrix<double, 3, 4>& M) {
  std::string out;
  char buf[32];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buf, sizeof(buf), "%.12e", M(r, c));
      out += (out.empty() ? "" : " ") + std::string(buf);
    }
  }
  return out;
}

std::ofstream OpenOrThrow(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  return out;
}

}  // namespace

std::string KittiCalibText(const StereoRigConfig& rig) {
  const PinholeCamera k = rig.Camera();
  if (k.HasDistortion()) {
    // KITTI's calib.txt describes ideal rectified cameras; distorted images would not match it.
    throw std::invalid_argument("KITTI layout: the rig has lens distortion (k1 k2 p1 p2 = " +
                                std::to_string(k.k1) + " " + std::to_string(k.k2) + " " +
                                std::to_string(k.p1) + " " + std::to_string(k.p2) +
                                "); calib.txt can only describe undistorted rectified images");
  }
  Eigen::Matrix3d K;
  K << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> P0, P1;
  P0 << K, Eigen::Vector3d::Zero();
  // Rectified right camera: p_right = p_left + t with t = T_right_left translation (-b, 0, 0).
  P1 << K, K * rig.T_right_left().translation();
  const Eigen::Matrix<double, 3, 4> Tr = rig.T_body_left().inverse().matrix().topRows<3>();
  std::ostringstream s;
  s << "P0: " << Row12(P0) << "\nP1: " << Row12(P1) << "\nP2: " << Row12(P0) << "\nP3: " << Row12(P1)
    << "\nTr: " << Row12(Tr) << "\n";
  return s.str();
}

KittiWriter::KittiWriter(const std::string& dir, const StereoRigConfig& rig) : dir_(dir) {
  for (const char* sub : {"image_0", "image_1"}) {
    std::error_code ec;
    std::filesystem::create_directories(dir + "/" + sub, ec);
    if (ec) throw std::runtime_error(dir + "/" + sub + ": cannot create directory (" + ec.message() + ")");
  }
  std::ofstream calib = OpenOrThrow(dir + "/calib.txt");
  calib << KittiCalibText(rig);
  if (!calib) throw std::runtime_error(dir + "/calib.txt: write failed");
  times_ = OpenOrThrow(dir + "/times.txt");
  poses_ = OpenOrThrow(dir + "/poses.txt");
}

std::string KittiWriter::ImagePath(int cam) const {
  char name[16];
  std::snprintf(name, sizeof(name), "%06d.png", index_);
  return dir_ + "/image_" + std::to_string(cam) + "/" + name;
}

void KittiWriter::AddStereoFrame(int64_t t_ns, const cv::Mat& left, const cv::Mat& right,
                                 const Eigen::Isometry3d& T_world_left) {
  const cv::Mat* images[2] = {&left, &right};
  for (int cam = 0; cam < 2; ++cam) {
    const std::string path = ImagePath(cam);
    if (!cv::imwrite(path, *images[cam], {cv::IMWRITE_PNG_COMPRESSION, 1})) {
      throw std::runtime_error(path + ": cannot write PNG");
    }
  }
  AppendTimeAndPose(t_ns, T_world_left);
}

void KittiWriter::LinkStereoFrame(int64_t t_ns, const std::string& left_png,
                                  const std::string& right_png, const Eigen::Isometry3d& T_world_left) {
  const std::string* sources[2] = {&left_png, &right_png};
  for (int cam = 0; cam < 2; ++cam) {
    const std::string path = ImagePath(cam);
    std::error_code ec;
    std::filesystem::remove(path, ec);  // a link or file of an earlier run: link afresh
    ec.clear();
    std::filesystem::create_hard_link(*sources[cam], path, ec);
    if (ec) std::filesystem::copy_file(*sources[cam], path, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) throw std::runtime_error(path + ": cannot link or copy " + *sources[cam] + " (" + ec.message() + ")");
  }
  AppendTimeAndPose(t_ns, T_world_left);
}

void KittiWriter::AppendTimeAndPose(int64_t t_ns, const Eigen::Isometry3d& T_world_left) {
  if (index_ == 0) T_first_world_ = T_world_left.inverse();
  // Fixed seconds with 9 decimals from the integer nanoseconds (KITTI's own "%e" form keeps 7
  // digits, and a double holds only ~0.2 us at epoch scale); text readers take both forms.
  times_ << SecondsText(t_ns) << '\n';
  poses_ << Row12((T_first_world_ * T_world_left).matrix().topRows<3>()) << '\n';
  times_.flush();
  poses_.flush();
  if (!times_ || !poses_) throw std::runtime_error(dir_ + ": times.txt/poses.txt write failed");
  ++index_;
}

}  // namespace regolith::sim
