#include "sim/render/exr_io.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <stdexcept>

namespace regolith::sim {

void WriteExrFloat(const std::string& path, const cv::Mat& image, const std::string& channel) {
  if (image.type() != CV_32FC1 || image.empty())
    throw std::invalid_argument("WriteExrFloat " + path + ": image must be non-empty CV_32FC1");
  const cv::Mat img = image.isContinuous() ? image : image.clone();
  try {
    Imf::Header header(img.cols, img.rows);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.zipCompressionLevel() = 1;  // lossless either way; level 1 is several times faster
    header.channels().insert(channel, Imf::Channel(Imf::FLOAT));
    Imf::OutputFile file(path.c_str(), header);
    Imf::FrameBuffer fb;
    fb.insert(channel, Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(img.ptr<float>())),
                                  sizeof(float), sizeof(float) * img.cols));
    file.setFrameBuffer(fb);
    file.writePixels(img.rows);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write EXR " + path + ": " + e.what());
  }
}

cv::Mat ReadExrFloat(const std::string& path, const std::string& channel) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    if (!file.header().channels().findChannel(channel))
      throw std::runtime_error("no channel '" + channel + "'");
    cv::Mat out(h, w, CV_32FC1);
    Imf::FrameBuffer fb;
    char* base = reinterpret_cast<char*>(out.ptr<float>()) -
                 (static_cast<ptrdiff_t>(dw.min.x) + static_cast<ptrdiff_t>(dw.min.y) * w) * sizeof(float);
    fb.insert(channel, Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * w));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return out;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read EXR " + path + " channel " + channel + ": " + e.what());
  }
}

}  // namespace regolith::sim
