#pragma once
// Training images of `regolith vocab train`: image files, folders of images, or EuRoC/ASL
// datasets (their mav0/cam0/data), and their ORB descriptors exactly as keyframes extract them.
#include <functional>
#include <string>
#include <vector>

#include "slam/loop/bow/descriptor.h"

namespace regolith::tools {

/// Every image under the arguments, in a fixed (sorted) order; every `stride`-th image of each
/// folder. Throws naming the argument that is neither an image, a folder of images nor a dataset.
std::vector<std::string> ListTrainingImages(const std::vector<std::string>& inputs, int stride);

/// ORB descriptors of each image with the keyframe extractor's defaults (KeyframeConfig), in
/// parallel; `progress(done)` as images finish. Throws naming an unreadable image.
std::vector<std::vector<slam::bow::Descriptor>> ExtractTrainingDescriptors(
    const std::vector<std::string>& images, const std::function<void(int)>& progress);

}  // namespace regolith::tools
