// Wheel tracks (issue 33, item 4): a strip of the wheel's width along the wheel's path, there
// only after the wheel passed, the first pass's time kept; the rut's slopes and grouser marks as
// configured; and in a rendered view the rut's bottom is exactly the compacted soil's albedo.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "render_test_util.h"
#include "sim/render/renderer.h"
#include "sim/render/wheel_tracks.h"

namespace regolith::sim {
namespace {

/// A wheel driving east along y = y0 from x = 0 to 4 m at 0.2 m/s from t0, sampled every 1 cm
/// and simplified (SimplifyTrack: 0.5 m chords on a straight line).
std::vector<TrackSegment> DriveEast(float y0, float t0_s) {
  std::vector<TrackSample> samples;
  for (int k = 0; k <= 400; ++k) samples.push_back({Eigen::Vector2f(0.01f * k, y0), t0_s + 0.01f * k / 0.2f});
  return SimplifyTrack(samples);
}

TEST(WheelTracks, SimplifyKeepsTheEndsTimesAndLengthAndFollowsABend) {
  const std::vector<TrackSegment> line = DriveEast(0.0f, 2.0f);
  ASSERT_EQ(line.size(), 8u) << "4 m in chords of at most 0.5 m";
  EXPECT_FLOAT_EQ(line.front().t_s, 2.0f);
  EXPECT_NEAR(line.back().t_end_s, 22.0f, 1e-4f);
  EXPECT_NEAR(line.back().s_m + (line.back().b - line.back().a).norm(), 4.0f, 1e-4f);
  for (size_t i = 1; i < line.size(); ++i) EXPECT_EQ(line[i].a, line[i - 1].b) << "a chain";
  std::vector<TrackSample> arc;  // a quarter circle of radius 1 m in 1 cm steps
  for (int k = 0; k <= 157; ++k) arc.push_back({Eigen::Vector2f(std::cos(0.01f * k), std::sin(0.01f * k)), 0.1f * k});
  const std::vector<TrackSegment> bend = SimplifyTrack(arc, 0.001f);
  EXPECT_GT(bend.size(), 10u) << "a bend needs many chords at 1 mm";
  EXPECT_LT(bend.size(), 30u) << "but far fewer than samples";
  for (const TrackSegment& s : bend) {
    const Eigen::Vector2f mid = 0.5f * (s.a + s.b);
    EXPECT_LT(1.0f - mid.norm(), 0.0011f) << "chord sagitta within the tolerance";
  }
}

TEST(WheelTracks, AStripOfTheWheelWidthThereOnlyAfterTheWheelPassed) {
  const WheelTracks tracks(DriveEast(0.0f, 0.0f), 0.1f);
  TrackPoint p;
  ASSERT_TRUE(tracks.At(1.0f, 0.04f, 100.0f, &p));
  EXPECT_NEAR(p.t_s, 5.0f, 1e-4f) << "the wheel crossed x = 1 m at 5 s (in time along the chord)";
  EXPECT_NEAR(p.lateral_m, 0.04f, 1e-5f) << "+ to the left of the direction of travel (east: north)";
  EXPECT_NEAR(p.along_m, 1.0f, 1e-4f);
  EXPECT_NEAR(p.dir.x(), 1.0f, 1e-6f);
  ASSERT_TRUE(tracks.At(1.0f, -0.03f, 100.0f, &p));
  EXPECT_NEAR(p.lateral_m, -0.03f, 1e-5f);
  ASSERT_TRUE(tracks.At(1.02f, 0.04f, 100.0f, &p));
  EXPECT_NEAR(p.t_s, 5.1f, 1e-4f) << "the time at the foot point, not at the previous chord's round end";
  EXPECT_FALSE(tracks.At(1.0f, 0.06f, 100.0f, &p)) << "beyond half the wheel width";
  EXPECT_FALSE(tracks.At(1.0f, 0.0f, 4.7f, &p)) << "before the wheel got there (its contact 6 cm short)";
  EXPECT_TRUE(tracks.At(1.0f, 0.0f, 5.1f, &p));
  EXPECT_FALSE(tracks.At(5.0f, 0.0f, 100.0f, &p)) << "past the end of the drive";
  EXPECT_FALSE(tracks.At(-20.0f, 7.0f, 100.0f, &p)) << "far from any track";
}

TEST(WheelTracks, TheFirstPassMakesTheRut) {
  std::vector<TrackSegment> both = DriveEast(0.0f, 0.0f);
  const std::vector<TrackSegment> again = DriveEast(0.02f, 300.0f);
  both.insert(both.begin(), again.begin(), again.end());  // the later pass listed first
  const WheelTracks tracks(both, 0.1f);
  TrackPoint p;
  ASSERT_TRUE(tracks.At(2.0f, 0.01f, 1000.0f, &p));
  EXPECT_NEAR(p.t_s, 10.0f, 1e-4f) << "the earliest pass counts";
  EXPECT_NEAR(p.lateral_m, 0.01f, 1e-5f) << "and its geometry";
  ASSERT_TRUE(tracks.At(2.0f, 0.065f, 1000.0f, &p)) << "only the second pass covers y = 0.065";
  EXPECT_NEAR(p.t_s, 310.0f, 1e-3f);
}

TEST(WheelTracks, RimsSlopeByDepthOverRimAndGrousersFadeWithTheFootprint) {
  TrackShape shape;
  shape.depth_m = 0.01f;
  shape.rim_m = 0.02f;
  shape.grouser_m = 0.0f;
  TrackPoint p;
  p.dir = Eigen::Vector2f(0.0f, 1.0f);  // driving north: left is west
  p.lateral_m = 0.0f;
  EXPECT_EQ(TrackSlope(shape, 0.1f, p, 0.001f).norm(), 0.0f) << "flat bottom";
  p.lateral_m = 0.04f;  // in the left rim (0.03 .. 0.05): the ground rises towards the west
  const Eigen::Vector2f g = TrackSlope(shape, 0.1f, p, 0.001f);
  EXPECT_NEAR(g.x(), -0.5f, 1e-6f);
  EXPECT_NEAR(g.y(), 0.0f, 1e-6f);
  p.lateral_m = -0.04f;
  EXPECT_NEAR(TrackSlope(shape, 0.1f, p, 0.001f).x(), 0.5f, 1e-6f) << "the right rim rises east";
  shape.grouser_m = 0.004f;
  shape.grouser_spacing_m = 0.04f;
  p.lateral_m = 0.0f;
  p.along_m = 0.01f;  // a quarter period: the steepest flank, dh/ds = -g/2 · 2π/λ
  EXPECT_NEAR(TrackSlope(shape, 0.1f, p, 0.0f).y(), -0.5f * 0.004f * 2.0f * M_PI / 0.04f, 1e-5f);
  EXPECT_NEAR(TrackSlope(shape, 0.1f, p, 0.005f).y(), -0.5f * 0.004f * 2.0f * M_PI / 0.04f * 0.5f, 1e-5f)
      << "half faded at half of a quarter period's footprint";
  EXPECT_EQ(TrackSlope(shape, 0.1f, p, 0.01f).norm(), 0.0f) << "unresolved at a quarter period";
}

terrain::Terrain Flat() { return testing::MakeTerrain(8.0, 0.05, [](double, double) { return 0.0; }, 0.3, 0.0); }

/// A wheel's track north-south through x = 0, passed at t = -1 s (before a view at time 0).
std::shared_ptr<const WheelTracks> TrackThroughOrigin(float t_s) {
  std::vector<TrackSegment> s;
  for (int k = 0; k < 200; ++k) {
    const float y = -1.0f + 0.01f * k;
    s.push_back({Eigen::Vector2f(0.0f, y), Eigen::Vector2f(0.0f, y + 0.01f), t_s, t_s, 0.01f * k});
  }
  return std::make_shared<const WheelTracks>(s, 0.1f);
}

TEST(WheelTracksRender, TheRutsBottomHasTheCompactedAlbedoAndAFutureTrackChangesNothing) {
  const terrain::Terrain t = Flat();
  const StereoRigConfig rig = testing::SmallRig();
  RenderConfig config = testing::LinearConfig();
  config.rover.tracks = true;
  config.rover.grouser_height_m = 0.0;
  config.rover.track_albedo_factor = 0.7;
  const std::array<Eigen::Vector3d, 4> footprint{};
  const StereoRenderer with(t, rig, config, rig.Geometry(), footprint, TrackThroughOrigin(-1.0f));
  const StereoRenderer later(t, rig, config, rig.Geometry(), footprint, TrackThroughOrigin(5.0f));
  RenderConfig off = config;
  off.rover.tracks = false;
  const StereoRenderer plain(t, rig, off);
  const Lighting sun = testing::Sun(90.0, 60.0, 0.0);
  const Eigen::Isometry3d T_world_cam = testing::LookDown(Eigen::Vector3d(0.0, 0.0, 1.0));
  const cv::Mat a = plain.TraceRadiance(T_world_cam, sun, 0).image, b = with.TraceRadiance(T_world_cam, sun, 0).image,
                c = later.TraceRadiance(T_world_cam, sun, 0).image;
  EXPECT_EQ(cv::norm(a, c, cv::NORM_INF), 0.0) << "a track made after the view's time does not show";
  // Looking down from 1 m with f = 140 px: x = 0 is the centre column; the rut's bottom spans
  // |x| < 0.05 - 0.015 m, i.e. ±4.9 px. 20 px away the ground is untouched.
  const int cu = 80, cv_ = 60;
  EXPECT_NEAR(b.at<float>(cv_, cu) / a.at<float>(cv_, cu), 0.7f, 1e-5f) << "the rut's bottom";
  EXPECT_EQ(b.at<float>(cv_, cu + 20), a.at<float>(cv_, cu + 20)) << "beside the track";
  // Sun from the east: the rut's west rim faces it (brighter), the east rim faces away (darker).
  const float west_rim = b.at<float>(cv_, cu - 6) / a.at<float>(cv_, cu - 6);
  const float east_rim = b.at<float>(cv_, cu + 6) / a.at<float>(cv_, cu + 6);
  EXPECT_GT(west_rim, 0.7f * 1.05f) << "west rim lit";
  EXPECT_LT(east_rim, 0.7f * 0.95f) << "east rim in its own slope's shade";
}

TEST(WheelTracksRender, TracksOnNeedTheDrivesTracks) {
  const terrain::Terrain t = Flat();
  const StereoRigConfig rig = testing::SmallRig();
  RenderConfig config = testing::LinearConfig();
  config.rover.tracks = true;
  EXPECT_THROW(StereoRenderer(t, rig, config, rig.Geometry(), std::array<Eigen::Vector3d, 4>{}), std::invalid_argument);
  EXPECT_THROW(StereoRenderer(t, rig, config), std::invalid_argument);
}

}  // namespace
}  // namespace regolith::sim
