#include "sim/export/frame_overlap.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace regolith::sim {
namespace {

/// Normalised ray (x, y) of pixel (u, v): the camera's inverse distortion (camera.h).
Eigen::Vector2d UnprojectPixel(const PinholeCamera& k, double u, double v) {
  const Eigen::Vector2d d((u - k.cx) / k.fx, (v - k.cy) / k.fy);
  return k.HasDistortion() ? k.Undistort(d) : d;
}

/// Depth of the subsampled grid at full-resolution pixel (u, v): bilinear where the four
/// neighbours are valid and agree (smooth surface), nearest neighbour otherwise; 0 = none.
float SampleDepth(const cv::Mat& grid, int stride, double u, double v, double tol) {
  const double gx = (u - stride / 2) / stride, gy = (v - stride / 2) / stride;
  const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
  const int nx = std::clamp(static_cast<int>(std::lround(gx)), 0, grid.cols - 1);
  const int ny = std::clamp(static_cast<int>(std::lround(gy)), 0, grid.rows - 1);
  const float nearest = grid.at<float>(ny, nx);
  if (x0 < 0 || y0 < 0 || x0 + 1 >= grid.cols || y0 + 1 >= grid.rows) return nearest;
  const float d00 = grid.at<float>(y0, x0), d01 = grid.at<float>(y0, x0 + 1);
  const float d10 = grid.at<float>(y0 + 1, x0), d11 = grid.at<float>(y0 + 1, x0 + 1);
  const float lo = std::min({d00, d01, d10, d11}), hi = std::max({d00, d01, d10, d11});
  if (lo <= 0.0f || hi - lo > 4.0 * tol) return nearest;
  const double fx = gx - x0, fy = gy - y0;
  return static_cast<float>((1 - fy) * ((1 - fx) * d00 + fx * d01) + fy * ((1 - fx) * d10 + fx * d11));
}

/// Angle between the optical axes of two cameras projected onto the world ground plane [rad];
/// an axis looking straight down has no heading and gives 0.
double HeadingDifference(const Eigen::Isometry3d& T_world_a, const Eigen::Isometry3d& T_world_b) {
  const Eigen::Vector3d za = T_world_a.linear().col(2), zb = T_world_b.linear().col(2);
  if (za.head<2>().norm() < 1e-9 || zb.head<2>().norm() < 1e-9) return 0.0;
  return std::abs(std::remainder(std::atan2(za.y(), za.x()) - std::atan2(zb.y(), zb.x()), 2.0 * M_PI));
}

}  // namespace

bool FrameOverlapConfig::IsValid(std::string* why) const {
  auto fail = [&](const char* what) {
    if (why) *why = what;
    return false;
  };
  if (!(min_separation_s >= 0)) return fail("min_separation_s must be >= 0");
  if (!(min_overlap >= 0 && min_overlap <= 1)) return fail("min_overlap must be in [0, 1]");
  if (depth_stride_px < 1) return fail("depth_stride_px must be >= 1");
  if (point_stride < 1) return fail("point_stride must be >= 1");
  if (!(depth_tolerance_m > 0) || !(depth_tolerance_rel >= 0)) return fail("depth tolerances must be > 0");
  if (!(near_range_m > 0) || !std::isfinite(near_range_m)) return fail("near_range_m must be > 0");
  return true;
}

FrameOverlap::FrameOverlap(const PinholeCamera& camera, FrameOverlapConfig config)
    : camera_(camera), config_(config) {
  std::string why;
  if (!config_.IsValid(&why)) throw std::invalid_argument("FrameOverlapConfig: " + why);
}

void FrameOverlap::AddFrame(int64_t t_ns, const Eigen::Isometry3d& T_world_cam, const cv::Mat& depth,
                            const cv::Mat& semantic) {
  if (depth.type() != CV_32FC1 || depth.cols != camera_.width || depth.rows != camera_.height) {
    throw std::invalid_argument("FrameOverlap::AddFrame: depth must be CV_32FC1 of the camera's size");
  }
  if (!semantic.empty() && (semantic.type() != CV_8UC1 || semantic.size() != depth.size())) {
    throw std::invalid_argument("FrameOverlap::AddFrame: semantic must be CV_8UC1 of the depth's size");
  }
  constexpr uint8_t kGround = 1;  // terrain::SurfaceId::kGround (sim/export does not see terrain/)
  const int s = config_.depth_stride_px;
  Frame f;
  f.t_ns = t_ns;
  f.T_cam_world = T_world_cam.inverse();
  f.depth = cv::Mat(camera_.height / s, camera_.width / s, CV_32FC1);
  for (int r = 0; r < f.depth.rows; ++r) {
    for (int c = 0; c < f.depth.cols; ++c) f.depth.at<float>(r, c) = depth.at<float>(r * s + s / 2, c * s + s / 2);
  }
  for (int r = 0; r < f.depth.rows; r += config_.point_stride) {
    for (int c = 0; c < f.depth.cols; c += config_.point_stride) {
      const float z = f.depth.at<float>(r, c);
      if (!(z > 0.0f) || !std::isfinite(z) || z > config_.near_range_m) continue;
      if (!semantic.empty() && semantic.at<uint8_t>(r * s + s / 2, c * s + s / 2) != kGround) continue;
      const Eigen::Vector2d xy = UnprojectPixel(camera_, c * s + s / 2, r * s + s / 2);
      const Eigen::Vector3d p_cam(xy.x() * z, xy.y() * z, z);
      if (p_cam.norm() > config_.near_range_m) continue;
      const Eigen::Vector3d p_world = T_world_cam * p_cam;
      f.points_world.push_back(p_world.cast<float>());
      f.box.extend(f.points_world.back());
    }
  }
  if (!f.box.isEmpty()) {
    const float grow = static_cast<float>(config_.depth_tolerance_m + config_.depth_tolerance_rel * f.box.diagonal().norm());
    f.box.min().array() -= grow;
    f.box.max().array() += grow;
  }
  frames_.push_back(std::move(f));
}

double FrameOverlap::Fraction(const Frame& a, const Frame& b, int step) const {
  int seen = 0, tested = 0;
  const int s = config_.depth_stride_px;
  for (size_t k = 0; k < a.points_world.size(); k += step) {
    ++tested;
    const Eigen::Vector3d p = b.T_cam_world * a.points_world[k].cast<double>();
    if (p.z() <= 1e-6 || p.norm() > config_.near_range_m) continue;
    const Eigen::Vector2d uv = camera_.Project(p);
    if (uv.x() < 0 || uv.y() < 0 || uv.x() > camera_.width - 1 || uv.y() > camera_.height - 1) continue;
    const double tol = config_.depth_tolerance_m + config_.depth_tolerance_rel * p.z();
    const float z_b = SampleDepth(b.depth, s, uv.x(), uv.y(), tol);
    if (z_b > 0.0f && std::abs(p.z() - z_b) < tol) ++seen;
  }
  return tested == 0 ? 0.0 : static_cast<double>(seen) / tested;
}

double FrameOverlap::Overlap(int i, int j) const {
  if (i < 0 || j < 0 || i >= frames() || j >= frames()) {
    throw std::out_of_range("FrameOverlap::Overlap: frame index out of range");
  }
  return Fraction(frames_[i], frames_[j], 1);
}

std::vector<FrameOverlapPair> FrameOverlap::ComputePairs() const {
  const int n = frames();
  const int64_t min_sep_ns = static_cast<int64_t>(config_.min_separation_s * 1e9);
  std::vector<std::vector<FrameOverlapPair>> per_frame(n);
  tbb::parallel_for(0, n, [&](int i) {
    const Frame& a = frames_[i];
    if (a.points_world.empty()) return;
    // ~1/16 of the points: rejects pairs far below the threshold at a fraction of the cost.
    const int coarse_step = 16;
    for (int j = 0; j < n; ++j) {
      const Frame& b = frames_[j];
      if (std::llabs(a.t_ns - b.t_ns) <= min_sep_ns || b.box.isEmpty()) continue;
      if (!a.box.intersects(b.box)) continue;  // j's surface must contain the points it sees
      if (a.points_world.size() > 64 * coarse_step &&
          Fraction(a, b, coarse_step) < 0.25 * config_.min_overlap) {
        continue;
      }
      const double overlap = Fraction(a, b, 1);
      if (overlap > config_.min_overlap) {
        const Eigen::Isometry3d T_world_a = a.T_cam_world.inverse(), T_world_b = b.T_cam_world.inverse();
        const double distance = (T_world_a.translation() - T_world_b.translation()).norm();
        per_frame[i].push_back({i, j, a.t_ns, b.t_ns, overlap, distance, HeadingDifference(T_world_a, T_world_b)});
      }
    }
  });
  std::vector<FrameOverlapPair> pairs;
  for (auto& v : per_frame) pairs.insert(pairs.end(), v.begin(), v.end());
  return pairs;
}

void WriteFrameOverlapCsv(const std::string& path, const std::vector<FrameOverlapPair>& pairs) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "#frame_i,frame_j,t_i [ns],t_j [ns],overlap,camera_distance [m],heading_difference [deg]\n";
  char buf[160];
  for (const auto& p : pairs) {
    std::snprintf(buf, sizeof(buf), "%d,%d,%lld,%lld,%.4f,%.3f,%.2f\n", p.i, p.j, static_cast<long long>(p.t_i_ns),
                  static_cast<long long>(p.t_j_ns), p.overlap, p.camera_distance_m,
                  p.heading_difference_rad * 180.0 / M_PI);
    out << buf;
  }
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace regolith::sim
