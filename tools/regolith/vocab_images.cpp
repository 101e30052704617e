#include "tools/regolith/vocab_images.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "slam/submap/keyframe.h"

namespace regolith::tools {
namespace {

namespace fs = std::filesystem;

bool IsImage(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm";
}

std::vector<std::string> ImagesIn(const fs::path& folder, int stride) {
  std::vector<std::string> all;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file() && IsImage(e.path())) all.push_back(e.path().string());
  std::sort(all.begin(), all.end());
  std::vector<std::string> kept;
  for (size_t i = 0; i < all.size(); i += static_cast<size_t>(stride)) kept.push_back(all[i]);
  return kept;
}

}  // namespace

std::vector<std::string> ListTrainingImages(const std::vector<std::string>& inputs, int stride) {
  std::vector<std::string> images;
  for (const std::string& input : inputs) {
    const fs::path p(input);
    std::vector<std::string> found;
    if (fs::is_regular_file(p) && IsImage(p)) {
      found = {input};
    } else if (fs::is_directory(p / "mav0" / "cam0" / "data")) {
      found = ImagesIn(p / "mav0" / "cam0" / "data", stride);
    } else if (fs::is_directory(p)) {
      found = ImagesIn(p, stride);
    } else {
      throw std::invalid_argument(input + ": not an image, a folder of images or a EuRoC dataset (mav0/cam0/data)");
    }
    if (found.empty()) throw std::invalid_argument(input + ": no .png/.jpg/.pgm images in it");
    images.insert(images.end(), found.begin(), found.end());
  }
  return images;
}

std::vector<std::vector<slam::bow::Descriptor>> ExtractTrainingDescriptors(
    const std::vector<std::string>& images, const std::function<void(int)>& progress) {
  std::vector<std::vector<slam::bow::Descriptor>> out(images.size());
  std::vector<std::string> errors(images.size());
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const slam::KeyframeConfig config;
  cv::parallel_for_(cv::Range(0, static_cast<int>(images.size())), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) {
      const cv::Mat image = cv::imread(images[static_cast<size_t>(i)], cv::IMREAD_GRAYSCALE);
      if (image.empty()) {
        errors[static_cast<size_t>(i)] = images[static_cast<size_t>(i)] + ": cannot read the image";
        continue;
      }
      slam::StereoCalibration calib;  // no disparity: the calibration is never used
      calib.width = image.cols;
      calib.height = image.rows;
      slam::Keyframe kf;
      slam::ExtractKeyframeFeatures(image, cv::Mat::zeros(image.size(), CV_32F), calib, config, &kf);
      out[static_cast<size_t>(i)] = slam::bow::FromMat(kf.descriptors);
      const int n = ++done;
      std::lock_guard<std::mutex> lock(progress_mutex);
      if (progress) progress(n);
    }
  });
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
  return out;
}

}  // namespace regolith::tools
