#pragma once
// Auto-exposure with a finite response speed (issue 14): the camera meters each frame and moves
// its log exposure towards the metered value with a first-order lag, so frame k is exposed with
// what the meter saw on frames before k (as a real AE loop does), not with frame k's own ideal.
#include <cstdint>

namespace regolith::sim {

class AutoExposure {
 public:
  /// time_constant_s = 0: every frame takes the previous frame's metered exposure.
  explicit AutoExposure(double time_constant_s) : tau_s_(time_constant_s) {}
  /// Exposure for the next frame [s]; 0 before the first Update (the renderer then meters the
  /// frame itself: the camera has been running and is settled when the sequence starts).
  double exposure_s() const { return exposure_s_; }
  /// Feeds the meter of the frame just taken (`metered_s` [s]) after `dt_s` since the last one:
  /// log t ← log t + (1 − exp(−dt/τ))·(log t_metered − log t).
  void Update(double metered_s, double dt_s);

 private:
  double tau_s_;
  double exposure_s_ = 0.0;
};

}  // namespace regolith::sim
