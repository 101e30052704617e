#include "slam/pipeline/pipeline.h"

#include "slam/pipeline/matcher_factory.h"

#include <stdexcept>

namespace regolith::slam {

Pipeline::Pipeline(const PipelineConfig& config, const StereoCalibration& calib, std::unique_ptr<Odometry> odometry)
    : Pipeline(config, calib, std::move(odometry), MakeMatchers(config)) {}

Pipeline::Pipeline(const PipelineConfig& config, const StereoCalibration& calib,
                   std::unique_ptr<Odometry> odometry, std::vector<std::unique_ptr<LoopMatcher>> matchers)
    : front_end_(config, calib, std::move(odometry)), back_end_(config, std::move(matchers)) {
  if (const std::string why = ConfigFitsCalibration(config.depth, calib); !why.empty()) throw std::invalid_argument(why);
}

void Pipeline::ProcessImu(const ImuSample& sample) { front_end_.ProcessImu(sample); }

// Paper Fig. 2: stereo depth and odometry feed the submap builder; every finished submap
// enters the pose graph and the candidate queue, and its candidates go to the matchers.
FrameResult Pipeline::ProcessStereoFrame(const StereoFrame& frame) {
  SubmapPtr closed;
  const FrameResult result = front_end_.ProcessStereoFrame(frame, &closed);
  if (closed) back_end_.AddSubmap(closed);
  return result;
}

void Pipeline::Finish() {
  if (SubmapPtr last = front_end_.Finish()) back_end_.AddSubmap(last);
}

}  // namespace regolith::slam
