#include "sim/export/depth_exr.h"

#include <stdexcept>

#include "sim/render/exr_io.h"

namespace regolith::sim {

// The dataset's depth files are the renderer's single-channel float EXR with channel "Z".
void WriteDepthExr(const std::string& path, const cv::Mat& depth) {
  if (depth.empty() || depth.type() != CV_32FC1) {
    throw std::invalid_argument(path + ": depth must be a non-empty CV_32FC1 image");
  }
  WriteExrFloat(path, depth, "Z");
}

cv::Mat ReadDepthExr(const std::string& path) { return ReadExrFloat(path, "Z"); }

}  // namespace regolith::sim
