#pragma once
// Rendered frames kept on disk and reused by later runs that render the same frames (issue 32):
// the points of a sun sweep share their whole first pass (a heading sweep's points share nothing
// yet: a drive's spline depends on the whole drive, docs/speed.md). A frame's key is a hash of everything that determines its images: the static inputs (the scenario without name, lighting, path, IMU, SLAM and
// CI sections: terrain, rig, render, sensors, faults, seeds), the frame index (noise streams), the
// frame's lighting, the auto-exposure state (the only state the camera carries from frame to
// frame) and the exact body poses over the exposure. Any input that differs changes the key, so
// the frame is rendered; two runs whose drives and lighting agree up to the fork share every
// frame before it. The first frame, whose exposure is still to be settled, is never cached. A cached frame holds
// the two 8-bit images and the exposure exactly, so a run that reads it is bit-identical to one
// that renders it. Files are written under a temporary name and renamed: concurrent runs (sweep
// --jobs) may share one folder.
#include <cstdint>
#include <optional>
#include <string>

#include "scenarios/scenario.h"
#include "sim/render/renderer.h"

namespace regolith::scenarios {

/// 128-bit key as 32 hex digits.
struct FrameKey {
  uint64_t hi = 0, lo = 0;
  std::string Hex() const;
  bool operator==(const FrameKey& o) const { return hi == o.hi && lo == o.lo; }
  bool operator!=(const FrameKey& o) const { return !(*this == o); }
};

/// The key of a scenario's frame stream before any frame: its values in effect (ScenarioToYaml)
/// with name, lighting, path, IMU, slam, expect and the frame/duration caps reset.
FrameKey StreamKey(const Scenario& scenario);
/// The key of frame k of the stream `stream`: its lighting, the exposure auto-exposure holds
/// before it (> 0, settled) and each camera's body poses over its exposure (a trigger skew
/// gives the right camera its own).
FrameKey FrameKeyOf(const FrameKey& stream, int k, const sim::Lighting& lighting, const sim::StereoExposure& exposure);

/// What a cached frame restores: the images and the exposure state, nothing else (no depth,
/// semantics or stage times: `regolith run` feeds the SLAM the images only).
struct CachedFrame {
  cv::Mat left, right;              ///< CV_8UC1
  double exposure_s = 0.0;
  double metered_exposure_s = 0.0;
};

class FrameCache {
 public:
  /// `dir` is created if missing. Throws std::runtime_error naming it when it cannot be.
  explicit FrameCache(std::string dir);
  /// The frame stored under `key`, if any and complete (a torn or foreign file is ignored).
  std::optional<CachedFrame> Load(const FrameKey& key) const;
  /// Stores the pair's images and exposure under `key` (temporary file + rename).
  void Store(const FrameKey& key, const sim::StereoPair& pair) const;
  const std::string& dir() const { return dir_; }

 private:
  std::string PathOf(const FrameKey& key) const;
  std::string dir_;
};

}  // namespace regolith::scenarios
