#pragma once
// Ground-truth depth as single-channel float OpenEXR: z-depth in metres, 0 = no hit, in channel
// "Y", the one-channel name OpenCV's cv::imread(path, IMREAD_UNCHANGED) (and Python's cv2.imread)
// reads as CV_32FC1. (OpenCV needs OPENCV_IO_ENABLE_OPENEXR=1 in the environment for any EXR.)
#include <opencv2/core.hpp>
#include <string>

namespace regolith::sim {

inline constexpr const char* kDepthExrChannel = "Y";

/// Writes a CV_32FC1 depth image; throws std::runtime_error naming the file on failure.
void WriteDepthExr(const std::string& path, const cv::Mat& depth);
/// Reads a depth EXR written by WriteDepthExr (channel "Y", or "Z" from older datasets); throws
/// naming the file on failure.
cv::Mat ReadDepthExr(const std::string& path);

}  // namespace regolith::sim
