#include "sim/export/depth_exr.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include <stdexcept>

namespace regolith::sim {

void WriteDepthExr(const std::string& path, const cv::Mat& depth) {
  if (depth.empty() || depth.type() != CV_32FC1) {
    throw std::invalid_argument(path + ": depth must be a non-empty CV_32FC1 image");
  }
  const cv::Mat d = depth.isContinuous() ? depth : depth.clone();
  try {
    Imf::Header header(d.cols, d.rows);
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    header.compression() = Imf::ZIP_COMPRESSION;
    header.zipCompressionLevel() = 1;  // lossless either way; level 1 is several times faster
    Imf::FrameBuffer frame;
    frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(d.ptr<float>())),
                                 sizeof(float), sizeof(float) * d.cols));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(d.rows);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot write EXR (" + e.what() + ")");
  }
}

cv::Mat ReadDepthExr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
    if (file.header().channels().findChannel("Z") == nullptr) {
      throw std::runtime_error("no Z channel");
    }
    cv::Mat depth(height, width, CV_32FC1);
    char* base = reinterpret_cast<char*>(depth.ptr<float>()) -
                 (static_cast<ptrdiff_t>(window.min.x) + static_cast<ptrdiff_t>(window.min.y) * width) *
                     static_cast<ptrdiff_t>(sizeof(float));
    Imf::FrameBuffer frame;
    frame.insert("Z", Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * width));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return depth;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot read depth EXR (" + e.what() + ")");
  }
}

}  // namespace regolith::sim
