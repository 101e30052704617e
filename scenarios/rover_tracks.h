#pragma once
// The wheel tracks of a scenario's drive (render.rover.tracks, sim/render/wheel_tracks.h).
#include <memory>

#include "scenarios/scenario.h"
#include "sim/motion/trajectory.h"
#include "sim/render/wheel_tracks.h"

namespace regolith::scenarios {

/// Each of the four wheels' ground contact (the path's footprint) along the whole trajectory,
/// sampled every kTrackStepS, as time-stamped segments; nullptr when render.rover.tracks is off.
std::shared_ptr<const sim::WheelTracks> WheelTracksOf(const Scenario& scenario, const sim::Trajectory& trajectory);

constexpr double kTrackStepS = 0.02;  ///< ≤ 8 mm of travel at the fastest path speeds (0.4 m/s) [s]

}  // namespace regolith::scenarios
