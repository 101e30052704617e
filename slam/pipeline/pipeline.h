#pragma once
// slam::Pipeline (DESIGN.md §4 pipeline/, paper Fig. 2): stereo depth -> odometry -> submaps
// with keyframes (FrontEnd) -> candidate queue -> loop matchers -> pose graph (BackEnd). One
// front end and one back end; `regolith run` instead drives one FrontEnd and several BackEnds.
// Synchronous and deterministic (parallelism lives inside the stages).
#include <memory>
#include <string>
#include <vector>

#include "slam/pipeline/back_end.h"
#include "slam/pipeline/front_end.h"

namespace regolith::slam {

class Pipeline {
 public:
  /// The matchers of config.matching (slam/pipeline/matcher_factory). Throws
  /// std::invalid_argument for an invalid config or calibration, or a strategy whose matcher
  /// is not implemented.
  Pipeline(const PipelineConfig& config, const StereoCalibration& calib, std::unique_ptr<Odometry> odometry);
  /// The given matchers (tests, custom matchers). config.matching stays the one source of the
  /// built-in ones: their modalities ("3d", "kf") must be the strategy's, or this throws
  /// std::invalid_argument naming both; matchers of other modalities may be added.
  Pipeline(const PipelineConfig& config, const StereoCalibration& calib,
           std::unique_ptr<Odometry> odometry, std::vector<std::unique_ptr<LoopMatcher>> matchers);

  void ProcessImu(const ImuSample& sample);
  FrameResult ProcessStereoFrame(const StereoFrame& frame);
  /// Closes the last submap (end of the sequence) and runs its loop candidates.
  void Finish();

  /// Every accepted frame's body pose in the world, from the latest graph estimate.
  std::vector<TimedPose> Trajectory() const { return back_end_.Trajectory(front_end_.open_submap()); }
  /// T_world_submap of a closed submap from the latest graph.
  Eigen::Isometry3d SubmapPose(int id) const { return back_end_.SubmapPose(id); }
  const std::vector<SubmapPtr>& submaps() const { return back_end_.submaps(); }
  const std::vector<ConstraintRecord>& constraints() const { return back_end_.constraints(); }
  const PoseGraph& graph() const { return back_end_.graph(); }
  const PipelineConfig& config() const { return back_end_.config(); }
  const Odometry& odometry() const { return front_end_.odometry(); }
  /// Degradations that did not stop the run (e.g. a failed covariance computation).
  const std::vector<std::string>& warnings() const { return back_end_.warnings(); }
  const FrontEnd& front_end() const { return front_end_; }
  const BackEnd& back_end() const { return back_end_; }

 private:
  FrontEnd front_end_;
  BackEnd back_end_;
};

}  // namespace regolith::slam
