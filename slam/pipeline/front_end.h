#pragma once
// The strategy-independent front end of slam::Pipeline (paper Fig. 2, left half): SGM stereo
// depth -> odometry -> submaps with keyframes. Nothing here depends on the matching strategy,
// so `regolith run` drives one FrontEnd and feeds its closed submaps to one BackEnd per strategy.
#include <memory>
#include <string>

#include "slam/frontend/odometry.h"
#include "slam/pipeline/pipeline_config.h"
#include "slam/submap/submap_builder.h"

namespace regolith::slam {

struct FrameResult {
  bool accepted = false;     ///< false: the frame was skipped, see reason
  std::string reason;
  OdometryEstimate odometry;
  bool new_submap = false;
  bool new_keyframe = false;
  int closed_submap = -1;    ///< id of the submap this frame closed, or -1
};

/// Wall-clock seconds of the front-end stages (measured for reports, never asserted). The
/// odometry and the depth run concurrently (ProcessOdometryAndDepth), so their times overlap.
struct FrontEndTimings {
  double odometry_s = 0.0;   ///< Odometry::ProcessFrame
  double depth_s = 0.0;      ///< SGM depth and the per-frame cloud
  double submap_s = 0.0;     ///< SubmapBuilder::AddFrame (clouds, keyframe features)
};

class FrontEnd {
 public:
  /// Throws std::invalid_argument for an invalid config or calibration, or no odometry.
  FrontEnd(const PipelineConfig& config, const StereoCalibration& calib, std::unique_ptr<Odometry> odometry);

  void ProcessImu(const ImuSample& sample);
  /// Depth, odometry and submap building for one frame; `*closed` gets the submap this frame
  /// closed (null otherwise).
  FrameResult ProcessStereoFrame(const StereoFrame& frame, SubmapPtr* closed);
  /// Closes the last submap at the end of the sequence; null if there is none.
  SubmapPtr Finish();

  /// The submap being built, or null.
  const Submap* open_submap() const { return submap_builder_.current(); }
  const Odometry& odometry() const { return *odometry_; }
  const StereoCalibration& calibration() const { return calib_; }
  const FrontEndTimings& timings() const { return timings_; }

 private:
  PipelineConfig config_;
  StereoCalibration calib_;
  std::unique_ptr<Odometry> odometry_;
  SubmapBuilder submap_builder_;
  FrontEndTimings timings_;
};

}  // namespace regolith::slam
