// No shipped scenario shows the edge of the world (issue 14). Along the whole path of every
// shipped scenario, in its full and its quick form, the left camera sees something wherever it
// looks more than 1° below the horizon: the tile, the far-field ring beyond it, or a lab wall.
// It also keeps rays from slipping between two cells of the ground grid: without Embree's robust
// mode, 6 of 352k pixels of the full lab's first frame saw the sky through the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenarios/rover_tracks.h"
#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "sim/motion/terrain_follow.h"
#include "sim/motion/trajectory.h"
#include "sim/render/renderer.h"
#include "terrain/terrain.h"

namespace regolith::scenarios {
namespace {

constexpr int kPoses = 12;  // spread evenly over the path, both ends included

struct HorizonCase {
  std::string scenario;
  bool quick;
};
void PrintTo(const HorizonCase& c, std::ostream* os) { *os << c.scenario << (c.quick ? " --quick" : ""); }

struct BelowTheHorizon {
  int pixels = 0;  ///< pixels whose ray points more than 1° below the horizon
  int sky = 0;     ///< of those, the ones that hit nothing
};

BelowTheHorizon CountBelowTheHorizon(const sim::RenderedView& view, const sim::PinholeCamera& cam,
                                     const Eigen::Isometry3d& T_world_cam) {
  const double limit = std::sin(-1.0 * M_PI / 180.0);
  BelowTheHorizon n;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector2d xy = cam.Undistort(Eigen::Vector2d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy));
      const Eigen::Vector3d d = T_world_cam.linear() * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
      if (d.z() / d.norm() >= limit) continue;
      ++n.pixels;
      n.sky += view.semantic.at<uint8_t>(v, u) == 0;
    }
  return n;
}

class Horizon : public ::testing::TestWithParam<HorizonCase> {};

TEST_P(Horizon, NoViewAlongThePathShowsTheEdgeOfTheWorld) {
  const HorizonCase c = GetParam();
  const Scenario s = LoadScenario(std::string(REGOLITH_SOURCE_DIR) + "/scenarios/" + c.scenario + ".yaml", {c.quick});
  const terrain::Terrain terrain = terrain::Generate(s.terrain);
  const sim::Trajectory trajectory(ScenarioPath(s), terrain.height);
  // The nominal rig (no calibration error), with the scenario's rover (render.rover) on its footprint.
  const sim::StereoRenderer renderer(terrain, s.rig, s.render, s.rig.Geometry(), sim::motion::WheelContactsBody(s.path),
                                     WheelTracksOf(s, trajectory));
  const sim::PinholeCamera cam = s.rig.Camera();
  for (int k = 0; k < kPoses; ++k) {
    const int64_t t_ns = trajectory.duration_ns() * k / (kPoses - 1);
    const Eigen::Isometry3d T_world_left = trajectory.At(t_ns).T_world_body * s.rig.T_body_left();
    const sim::RenderedView view = renderer.TraceRadiance(T_world_left, s.LightingAt(t_ns * 1e-9), k);
    const BelowTheHorizon below = CountBelowTheHorizon(view, cam, T_world_left);
    ASSERT_GT(below.pixels, cam.width * cam.height / 4) << c.scenario << ": the camera must look at the ground";
    ASSERT_EQ(below.sky, 0)
        << c.scenario << (c.quick ? " (quick)" : "") << " at t = " << t_ns * 1e-9 << " s, body at "
        << trajectory.At(t_ns).T_world_body.translation().transpose() << ": the edge of the world is in view";
  }
}

std::vector<HorizonCase> Cases() {
  std::vector<HorizonCase> cases;
  for (const char* name : {"demo_drive", "lab", "lab_long", "lab_corridor", "etna", "revisit"})
    for (const bool quick : {true, false}) cases.push_back({name, quick});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Shipped, Horizon, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<HorizonCase>& info) {
                           return info.param.scenario + (info.param.quick ? "_quick" : "_full");
                         });

}  // namespace
}  // namespace regolith::scenarios
