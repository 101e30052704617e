// `render.rover.shadow` through `regolith simulate`: the scenario's path footprint reaches the
// renderer, and under a low sun behind the rover the written left image has the body's shadow in
// it (only darker pixels, many of them in the centre columns where the mast's shadow falls).
// `render.rover.tracks`: the drive's wheel tracks follow the trajectory's wheel contacts in time.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "scenarios/rover_tracks.h"
#include "scenarios/scenario_yaml.h"
#include "scenarios/simulate.h"
#include "sim/motion/terrain_follow.h"
#include "terrain/terrain.h"

namespace regolith::scenarios {
namespace fs = std::filesystem;
namespace {

/// Heading east with the sun in the west, 25° up: the mast's shadow runs ahead into the view.
std::string TinyScenario(bool shadow) {
  return std::string(R"(name: tiny_shadow
seed: 5
terrain: {preset: etna, size_m: 8, resolution_m: 0.05, rocks: {enabled: false}}
rig: {width: 96, height: 64, fx: 80}
render: {sensor: {auto_exposure: false, exposure: 4, noise: false}, rover: {shadow: )") +
         (shadow ? "true" : "false") + R"(}}
lighting: [{from_s: 0, sun_azimuth_deg: 270, sun_elevation_deg: 25}]
path:
  segments:
    - line: {to: [1, 0]}
)";
}

cv::Mat FirstLeftImage(bool shadow) {
  const Scenario s = ParseScenarioText(TinyScenario(shadow), "tiny_shadow.yaml");
  const fs::path dir = fs::temp_directory_path() /
                       ("regolith_test_rover_" + std::to_string(shadow) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SimulateOptions options;
  options.compute_overlap = false;
  options.max_frames = 1;
  SimulateToDataset(s, dir.string(), options);
  fs::path first;
  for (const auto& e : fs::directory_iterator(dir / "mav0/cam0/data")) first = e.path();
  const cv::Mat image = cv::imread(first.string(), cv::IMREAD_GRAYSCALE);
  fs::remove_all(dir);
  return image;
}

TEST(RoverShadowDataset, TheWrittenImageHoldsTheShadowOfTheScenariosRover) {
  const cv::Mat lit = FirstLeftImage(false), shadowed = FirstLeftImage(true);
  ASSERT_FALSE(lit.empty());
  ASSERT_EQ(lit.size(), shadowed.size());
  int darker = 0, brighter = 0, centre_darker = 0;
  for (int v = 0; v < lit.rows; ++v)
    for (int u = 0; u < lit.cols; ++u) {
      const int a = lit.at<uint8_t>(v, u), b = shadowed.at<uint8_t>(v, u);
      brighter += b > a ? 1 : 0;
      const bool dark = b < 0.7 * a;
      darker += dark ? 1 : 0;
      centre_darker += dark && std::abs(u - lit.cols / 2) < 8 ? 1 : 0;
    }
  EXPECT_EQ(brighter, 0) << "a shadow only takes light away";
  EXPECT_GE(centre_darker, 20) << "the mast's shadow runs up the image centre";
  EXPECT_EQ(centre_darker, darker) << "nothing is shadowed away from the mast's line";
}

/// The left images of a drive east and back west over its own tracks, with tracks on or off.
std::vector<cv::Mat> OutAndBackImages(bool tracks) {
  const std::string yaml = std::string(R"(name: tiny_tracks
seed: 5
terrain: {preset: etna, size_m: 8, resolution_m: 0.05, rocks: {enabled: false}}
rig: {width: 96, height: 64, fx: 80, rate_hz: 2}
render: {sensor: {auto_exposure: false, exposure: 4, noise: false}, rover: {tracks: )") +
                           (tracks ? "true" : "false") + R"(}}
lighting: [{from_s: 0, sun_azimuth_deg: 180, sun_elevation_deg: 40}]
path:
  start: [-2, 0]
  speed_mps: 0.4
  segments:
    - line: {to: [1.5, 0]}
    - waypoints: [[1.5, 0.5], [-2, 0.5]]
)";
  const Scenario s = ParseScenarioText(yaml, "tiny_tracks.yaml");
  const fs::path dir = fs::temp_directory_path() / ("regolith_test_tracks_" + std::to_string(tracks) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SimulateOptions options;
  options.compute_overlap = false;
  SimulateToDataset(s, dir.string(), options);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir / "mav0/cam0/data")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<cv::Mat> images;
  for (const fs::path& f : files) images.push_back(cv::imread(f.string(), cv::IMREAD_GRAYSCALE));
  fs::remove_all(dir);
  return images;
}

TEST(RoverTracksDataset, TheWayBackSeesTheTracksOfTheWayOut) {
  const std::vector<cv::Mat> off = OutAndBackImages(false), on = OutAndBackImages(true);
  ASSERT_EQ(off.size(), on.size());
  ASSERT_GT(off.size(), 10u);
  const size_t half = off.size() / 3;  // still on the way out: the tracks are behind the cameras
  int changed_out = 0, changed_back = 0;
  for (size_t k = 0; k < off.size(); ++k) {
    const bool changed = cv::norm(off[k], on[k], cv::NORM_INF) > 0.0;
    (k < half ? changed_out : changed_back) += changed ? 1 : 0;
  }
  EXPECT_EQ(changed_out, 0) << "on the way out no track is in view yet";
  EXPECT_GE(changed_back, 3) << "the way back drives beside the tracks of the way out";
}

TEST(RoverTracksOfScenario, FollowTheTrajectorysWheelContactsInTime) {
  std::string yaml = TinyScenario(false);
  const Scenario off = ParseScenarioText(yaml, "tiny_tracks.yaml");
  yaml.replace(yaml.find("rover: {shadow: false}"), std::string("rover: {shadow: false}").size(), "rover: {tracks: true}");
  const Scenario s = ParseScenarioText(yaml, "tiny_tracks.yaml");
  const terrain::Terrain terrain = terrain::Generate(s.terrain);
  const sim::Trajectory trajectory(ScenarioPath(s), terrain.height);
  EXPECT_EQ(WheelTracksOf(off, trajectory), nullptr) << "no tracks when render.rover.tracks is off";
  const std::shared_ptr<const sim::WheelTracks> tracks = WheelTracksOf(s, trajectory);
  ASSERT_NE(tracks, nullptr);
  EXPECT_FLOAT_EQ(tracks->width_m(), static_cast<float>(s.render.rover.wheel_width_m));
  const std::array<Eigen::Vector3d, 4> contacts = sim::motion::WheelContactsBody(s.path);
  const int64_t t_ns = trajectory.duration_ns() / 2;
  const Eigen::Isometry3d T_world_body = trajectory.At(t_ns).T_world_body;
  for (const Eigen::Vector3d& c : {contacts[0], contacts[1]}) {  // the front wheels pass first
    const Eigen::Vector3d p = T_world_body * c;
    sim::TrackPoint point;
    ASSERT_TRUE(tracks->At(static_cast<float>(p.x()), static_cast<float>(p.y()), 1e9f, &point));
    EXPECT_NEAR(point.t_s, 1e-9 * t_ns, kTrackStepS + 1e-3) << "the wheel pressed its contact point then";
    EXPECT_NEAR(point.lateral_m, 0.0f, 2e-3f) << "on the wheel's centre line";
    EXPECT_FALSE(tracks->At(static_cast<float>(p.x()), static_cast<float>(p.y()), 1e-9f * t_ns - 0.5f, &point))
        << "half a second earlier the wheel was 10 cm short of it";
  }
}

}  // namespace
}  // namespace regolith::scenarios
