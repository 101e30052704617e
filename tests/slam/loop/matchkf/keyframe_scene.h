#pragma once
// Test helper: keyframes of the textured ground plane seen from the mast camera (exact depth,
// tests/slam/frontend/synthetic_stereo.h), and a small vocabulary trained on another texture
// so that it never sees the test views.
#include <memory>
#include <vector>

#include "slam/loop/bow/trainer.h"
#include "slam/submap/keyframe.h"
#include "tests/slam/submap/rover_scene.h"

namespace regolith::slam::testing {

inline TexturedPlane GroundWithTexture(uint64_t seed) {
  return {Eigen::Vector3d::UnitZ(), 0.0, 0.01, MakeTexture(1024, seed)};
}

/// A keyframe of `ground` with the body at T_world_body; T_submap_kf = T_submap_world·T_world_cam.
inline Keyframe PlaneKeyframe(const TexturedPlane& ground, const Eigen::Isometry3d& T_world_body,
                              const StereoCalibration& calib, int id,
                              const Eigen::Isometry3d& T_world_submap = Eigen::Isometry3d::Identity()) {
  const DepthFrame depth = ExactDepthFrame(ground, T_world_body, calib, id);
  Keyframe kf;
  kf.id = id;
  ExtractKeyframeFeatures(depth.left, depth.disparity_px, calib, KeyframeConfig{}, &kf);
  kf.T_submap_kf = T_world_submap.inverse() * T_world_body * calib.T_body_cam;
  kf.cov_submap_kf = 1e-6 * Matrix6d::Identity();
  return kf;
}

/// k = 10, L = 3 over views of texture 11 (the tests use other textures).
inline std::shared_ptr<const bow::Vocabulary> PlaneVocabulary(const StereoCalibration& calib) {
  static std::shared_ptr<const bow::Vocabulary> vocabulary = [&calib] {
    const TexturedPlane training = GroundWithTexture(11);
    std::vector<std::vector<bow::Descriptor>> images;
    for (int i = 0; i < 12; ++i) {
      const Keyframe kf = PlaneKeyframe(training, BodyPose(0.7 * i, 0.3 * (i % 3), 0.5 * i), calib, i);
      images.push_back(bow::FromMat(kf.descriptors));
    }
    bow::TrainerConfig config;
    config.k = 10;
    config.levels = 3;
    return std::make_shared<const bow::Vocabulary>(bow::TrainVocabulary(images, config));
  }();
  return vocabulary;
}

}  // namespace regolith::slam::testing
