#include "sim/export/depth_exr.h"

#include <stdexcept>

#include "sim/render/exr_io.h"

namespace regolith::sim {

// OpenCV's EXR decoder reads the channels R, G, B and Y only: a depth in "Z" (the name used
// before) comes back from cv::imread as all zeros, silently. So depth is written as "Y".
void WriteDepthExr(const std::string& path, const cv::Mat& depth) {
  if (depth.empty() || depth.type() != CV_32FC1) {
    throw std::invalid_argument(path + ": depth must be a non-empty CV_32FC1 image");
  }
  WriteExrFloat(path, depth, kDepthExrChannel);
}

cv::Mat ReadDepthExr(const std::string& path) {
  try {
    return ReadExrFloat(path, kDepthExrChannel);
  } catch (const std::runtime_error& first) {
    try {
      return ReadExrFloat(path, "Z");  // datasets written before the channel was renamed
    } catch (const std::runtime_error&) {
      throw first;
    }
  }
}

}  // namespace regolith::sim
