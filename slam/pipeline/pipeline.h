#pragma once
// slam::Pipeline (DESIGN.md §4 pipeline/, paper Fig. 2): stereo depth -> odometry -> submaps
// with keyframes -> candidate queue -> loop matchers -> pose graph. One member per stage;
// synchronous and deterministic (parallelism lives inside the stages).
#include <memory>
#include <string>
#include <vector>

#include "slam/backend/pose_graph.h"
#include "slam/frontend/odometry.h"
#include "slam/loop/candidates.h"
#include "slam/loop/loop_matcher.h"
#include "slam/pipeline/pipeline_config.h"
#include "slam/submap/submap_builder.h"

namespace regolith::slam {

/// One candidate pair as a matcher saw it: accepted with its constraint, or the reason why not.
struct ConstraintRecord {
  int64_t query_id = 0;      ///< the newer submap
  int64_t match_id = 0;      ///< the older submap
  std::string modality;      ///< "3d", "kf", or "none" when no matcher ran
  double overlap_score = 0;  ///< candidate score from the queue [-]
  bool accepted = false;
  std::string reason;        ///< rejection reason (empty when accepted)
  Eigen::Isometry3d T_query_match = Eigen::Isometry3d::Identity();  ///< measured (or prior if none)
  Matrix6d cov = Matrix6d::Zero();
  int edge_id = -1;          ///< pose-graph edge when accepted
};

struct FrameResult {
  bool accepted = false;     ///< false: the frame was skipped, see reason
  std::string reason;
  OdometryEstimate odometry;
  bool new_submap = false;
  bool new_keyframe = false;
  int closed_submap = -1;    ///< id of the submap this frame closed, or -1
};

struct TimedPose {
  int64_t t_ns = 0;
  int submap_id = -1;
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
};

class Pipeline {
 public:
  /// Throws std::invalid_argument for an invalid config or calibration.
  Pipeline(const PipelineConfig& config, const StereoCalibration& calib,
           std::unique_ptr<Odometry> odometry, std::vector<std::unique_ptr<LoopMatcher>> matchers = {});

  void ProcessImu(const ImuSample& sample);
  FrameResult ProcessStereoFrame(const StereoFrame& frame);
  /// Closes the last submap (end of the sequence) and runs its loop candidates.
  void Finish();

  /// Every accepted frame's body pose in the world, from the latest graph estimate.
  std::vector<TimedPose> Trajectory() const;
  /// T_world_submap of a closed submap from the latest graph.
  Eigen::Isometry3d SubmapPose(int id) const;
  const std::vector<SubmapPtr>& submaps() const { return submaps_; }
  const std::vector<ConstraintRecord>& constraints() const { return constraints_; }
  const PoseGraph& graph() const { return graph_; }
  const PipelineConfig& config() const { return config_; }
  const Odometry& odometry() const { return *odometry_; }
  /// Degradations that did not stop the run (e.g. a failed covariance computation).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void CloseSubmap(const std::shared_ptr<Submap>& submap);
  void AddSubmapToGraph(const Submap& submap);
  void QueueCandidates(const Submap& submap);
  void ProcessCandidates();
  void MatchCandidate(const Candidate& candidate);

  PipelineConfig config_;
  StereoCalibration calib_;
  std::unique_ptr<Odometry> odometry_;
  SubmapBuilder submap_builder_;
  CandidateQueue candidate_queue_;
  std::vector<std::unique_ptr<LoopMatcher>> matchers_;
  PoseGraph graph_;
  std::vector<SubmapPtr> submaps_;
  std::vector<ConstraintRecord> constraints_;
  std::vector<std::string> warnings_;
};

}  // namespace regolith::slam
