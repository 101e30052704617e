#include "slam/pipeline/front_end.h"

#include <stdexcept>

#include "slam/common/stopwatch.h"
#include "slam/frontend/odometry_and_depth.h"

namespace regolith::slam {
namespace {

using Clock = SteadyClock;

// Empty when the frame fits the calibration, else why not (named by its time).
std::string CheckFrame(const StereoFrame& frame, const StereoCalibration& calib) {
  const std::string at = "frame t_ns=" + std::to_string(frame.t_ns) + ": ";
  for (const auto* image : {&frame.left, &frame.right}) {
    const char* side = image == &frame.left ? "left" : "right";
    if (image->empty()) return at + side + " image is empty";
    if (image->type() != CV_8UC1) return at + side + " image is not 8-bit grey (CV_8UC1)";
    if (image->cols != calib.width || image->rows != calib.height) {
      return at + side + " image is " + std::to_string(image->cols) + "x" + std::to_string(image->rows) +
             ", the calibration says " + std::to_string(calib.width) + "x" + std::to_string(calib.height);
    }
  }
  return "";
}

}  // namespace

FrontEnd::FrontEnd(const PipelineConfig& config, const StereoCalibration& calib, std::unique_ptr<Odometry> odometry)
    : config_(CheckedPipelineConfig(config)),
      calib_(calib),
      odometry_(std::move(odometry)),
      submap_builder_(config.submap, calib) {
  if (!odometry_) throw std::invalid_argument("Pipeline: no odometry given");
}

void FrontEnd::ProcessImu(const ImuSample& sample) { odometry_->ProcessImu(sample); }

FrameResult FrontEnd::ProcessStereoFrame(const StereoFrame& frame, SubmapPtr* closed) {
  if (closed) closed->reset();
  FrameResult result;
  result.reason = CheckFrame(frame, calib_);
  if (!result.reason.empty()) return result;
  const OdometryAndDepth step = ProcessOdometryAndDepth(*odometry_, frame, calib_, config_.depth);
  timings_.odometry_s += step.odometry_s;
  timings_.depth_s += step.depth_s;
  result.odometry = step.odometry;
  if (!result.odometry.valid) {
    result.reason = "odometry: " + result.odometry.reason;
    return result;
  }
  const auto t0 = Clock::now();
  const SubmapFrameResult built = submap_builder_.AddFrame(step.depth, result.odometry, *odometry_);
  timings_.submap_s += SecondsSince(t0);
  result.accepted = built.accepted;
  result.reason = built.reason;
  result.new_submap = built.new_submap;
  result.new_keyframe = built.new_keyframe;
  if (built.finished) {
    result.closed_submap = built.finished->id;
    if (closed) *closed = built.finished;
  }
  return result;
}

SubmapPtr FrontEnd::Finish() { return submap_builder_.Finish(); }

}  // namespace regolith::slam
