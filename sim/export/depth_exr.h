#pragma once
// Ground-truth depth as single-channel float OpenEXR ("Z", z-depth in metres, 0 = no hit).
#include <opencv2/core.hpp>
#include <string>

namespace regolith::sim {

/// Writes a CV_32FC1 depth image; throws std::runtime_error naming the file on failure.
void WriteDepthExr(const std::string& path, const cv::Mat& depth);
/// Reads the "Z" channel of an EXR written by WriteDepthExr; throws naming the file on failure.
cv::Mat ReadDepthExr(const std::string& path);

}  // namespace regolith::sim
