#pragma once
// Single-channel float EXR files (ground-truth z-depth), via OpenEXR directly: Debian's OpenCV
// disables its EXR codec at run time unless OPENCV_IO_ENABLE_OPENEXR is set. The default channel
// "Y" is the one-channel name OpenCV's decoder reads (it returns zeros for "Z").
#include <opencv2/core.hpp>

#include <string>

namespace regolith::sim {

/// Writes a CV_32FC1 image as a one-channel FLOAT EXR (ZIP compressed). Throws std::runtime_error
/// naming the path when the file cannot be written.
void WriteExrFloat(const std::string& path, const cv::Mat& image, const std::string& channel = "Y");
/// Reads the named FLOAT/HALF channel of an EXR file as CV_32FC1. Throws naming path and channel.
cv::Mat ReadExrFloat(const std::string& path, const std::string& channel = "Y");

}  // namespace regolith::sim
