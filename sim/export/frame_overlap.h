#pragma once
// Exact ground truth of revisits from stored depth and poses, without re-rendering:
// overlap(i, j) = fraction of frame i's ground-truth surface points (back-projected from its
// depth, subsampled) that frame j sees unoccluded: in front of j, inside its image, and with a
// predicted depth that agrees with j's own ground-truth depth there (so occluded points fail).
#include <Eigen/Geometry>
#include <Eigen/StdVector>
#include <opencv2/core.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/render/camera.h"

namespace regolith::sim {

struct FrameOverlapConfig {
  double min_separation_s = 30.0;     ///< only pairs further apart in time are evaluated [s]
  double min_overlap = 0.1;           ///< pairs above this fraction are listed [-]
  int depth_stride_px = 8;            ///< depth kept every n-th pixel on both axes (memory) [px]
  int point_stride = 2;               ///< frame i's points: every n-th kept sample per axis [-]
  double depth_tolerance_m = 0.05;    ///< depth agreement: |z - z_j| < tol_m + tol_rel·z [m]
  double depth_tolerance_rel = 0.02;  ///< relative part of the depth tolerance [-]
  bool IsValid(std::string* why) const;
};

struct FrameOverlapPair {
  int i = 0;             ///< frame whose points are tested (camera frame index)
  int j = 0;             ///< frame that must see them
  int64_t t_i_ns = 0;
  int64_t t_j_ns = 0;
  double overlap = 0.0;  ///< fraction of i's points seen by j [0..1]
};

class FrameOverlap {
 public:
  explicit FrameOverlap(const PinholeCamera& camera, FrameOverlapConfig config = {});
  /// Stores a subsampled copy of the depth (CV_32FC1 z-depth [m], 0 = no hit) and the pose.
  void AddFrame(int64_t t_ns, const Eigen::Isometry3d& T_world_cam, const cv::Mat& depth);
  /// Fraction of frame i's points that frame j sees (any time separation); 0 if i has no points.
  double Overlap(int i, int j) const;
  /// All ordered pairs more than min_separation_s apart with overlap > min_overlap, sorted by
  /// (i, j). Pairs whose surface bounding boxes are disjoint are skipped, and a coarse subset
  /// of points rejects pairs far below the threshold before the full test.
  std::vector<FrameOverlapPair> ComputePairs() const;
  int frames() const { return static_cast<int>(frames_.size()); }

 private:
  struct Frame {
    int64_t t_ns = 0;
    Eigen::Isometry3d T_cam_world;
    std::vector<Eigen::Vector3f> points_world;  ///< back-projected subsampled surface points
    cv::Mat depth;                               ///< subsampled depth (every stride-th pixel)
    Eigen::AlignedBox3f box;                     ///< bounds of points_world, grown by the tolerance
  };
  double Fraction(const Frame& a, const Frame& b, int step) const;
  PinholeCamera camera_;
  FrameOverlapConfig config_;
  std::vector<Frame> frames_;
};

/// CSV "frame_i,frame_j,t_i [ns],t_j [ns],overlap"; throws naming the file on failure.
void WriteFrameOverlapCsv(const std::string& path, const std::vector<FrameOverlapPair>& pairs);

}  // namespace regolith::sim
