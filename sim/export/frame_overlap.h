#pragma once
// Exact ground truth of revisits from stored depth and poses, without re-rendering (issue 14):
// overlap(i, j) = fraction of frame i's near ground points (back-projected from its depth,
// subsampled, semantic ground, closer than near_range_m to camera i) that frame j sees
// unoccluded within the same range: in front of j, inside its image, no further than
// near_range_m from camera j, and with a predicted depth that agrees with j's own ground-truth
// depth there (so occluded points fail). Near surface only, so a pair means the rover truly came
// back (the two cameras are at most 2·near_range_m apart), not that both views share a far field.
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
  double near_range_m = 4.0;          ///< only surface this close to both cameras counts [m]
  bool IsValid(std::string* why) const;
};

struct FrameOverlapPair {
  int i = 0;             ///< frame whose points are tested (camera frame index)
  int j = 0;             ///< frame that must see them
  int64_t t_i_ns = 0;
  int64_t t_j_ns = 0;
  double overlap = 0.0;  ///< fraction of i's near points seen by j [0..1]
  double camera_distance_m = 0.0;  ///< distance between the two camera centres [m]
  double heading_difference_rad = 0.0;  ///< angle between the optical axes projected on the ground plane, [0, π] [rad]
};

class FrameOverlap {
 public:
  explicit FrameOverlap(const PinholeCamera& camera, FrameOverlapConfig config = {});
  /// Stores a subsampled copy of the depth (CV_32FC1 z-depth [m], 0 = no hit) and the pose;
  /// semantic (CV_8UC1 terrain::SurfaceId, optional) keeps only ground pixels as frame i's points.
  void AddFrame(int64_t t_ns, const Eigen::Isometry3d& T_world_cam, const cv::Mat& depth,
                const cv::Mat& semantic = cv::Mat());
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

/// CSV "frame_i,frame_j,t_i [ns],t_j [ns],overlap,camera_distance [m],heading_difference [deg]";
/// throws naming the file on failure.
void WriteFrameOverlapCsv(const std::string& path, const std::vector<FrameOverlapPair>& pairs);

}  // namespace regolith::sim
