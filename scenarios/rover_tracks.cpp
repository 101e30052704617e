#include "scenarios/rover_tracks.h"

#include <array>
#include <cmath>
#include <vector>

#include "sim/motion/terrain_follow.h"

namespace regolith::scenarios {

std::shared_ptr<const sim::WheelTracks> WheelTracksOf(const Scenario& s, const sim::Trajectory& trajectory) {
  if (!s.render.rover.tracks) return nullptr;
  const std::array<Eigen::Vector3d, 4> contacts = sim::motion::WheelContactsBody(s.path);
  const int64_t step_ns = static_cast<int64_t>(std::llround(kTrackStepS * 1e9));
  const int64_t end_ns = trajectory.duration_ns();
  std::vector<std::vector<sim::TrackSample>> samples(contacts.size());
  for (int64_t t_ns = 0;; t_ns = std::min(t_ns + step_ns, end_ns)) {
    const Eigen::Isometry3d T_world_body = trajectory.At(t_ns).T_world_body;
    const float t_s = static_cast<float>(1e-9 * static_cast<double>(t_ns));
    for (int w = 0; w < 4; ++w) samples[w].push_back({(T_world_body * contacts[w]).head<2>().cast<float>(), t_s});
    if (t_ns >= end_ns) break;
  }
  return sim::TracksOfWheels(samples, static_cast<float>(s.render.rover.wheel_width_m));
}

}  // namespace regolith::scenarios
