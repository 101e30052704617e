// Invalid paths fail with a message naming the segment index and the field.
#include <gtest/gtest.h>

#include <functional>

#include "tests/sim/motion/motion_test_util.h"

namespace regolith::sim {
namespace {

using Kind = PathSegment::Kind;

std::string ErrorOf(const PathConfig& config) {
  const terrain::Heightfield ground = motion_test::MakeGround([](double, double) { return 0.0; }, -5, -5, 10, 0.1);
  try {
    Trajectory trajectory(config, ground);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

PathConfig TwoSegments(const std::function<void(PathSegment*)>& edit_second) {
  PathConfig config;
  PathSegment line;
  line.kind = Kind::kLine;
  line.to = {2.0, 0.0};
  PathSegment second;
  edit_second(&second);
  config.segments = {line, second};
  return config;
}

void ExpectMentions(const std::string& error, const std::vector<std::string>& parts) {
  for (const std::string& part : parts) EXPECT_NE(error.find(part), std::string::npos) << error;
}

TEST(PathConfig, DefaultsAreValid) {
  PathConfig config = TwoSegments([](PathSegment* s) { s->kind = Kind::kStop; s->duration_s = 1; });
  std::string why;
  EXPECT_TRUE(config.IsValid(&why)) << why;
}

TEST(PathConfig, NegativeSpeedIsRejected) {
  PathConfig config = TwoSegments([](PathSegment* s) { s->kind = Kind::kStop; s->duration_s = 1; });
  config.speed_mps = -0.2;
  ExpectMentions(ErrorOf(config), {"speed_mps", "-0.2"});
}

TEST(PathConfig, RevisitOfMissingSegmentNamesIndexAndField) {
  ExpectMentions(ErrorOf(TwoSegments([](PathSegment* s) {
                   s->kind = Kind::kRevisit;
                   s->revisit_segment = 4;
                 })),
                 {"path.segments[1] (revisit)", "revisit_segment = 4"});
  ExpectMentions(ErrorOf(TwoSegments([](PathSegment* s) {
                   s->kind = Kind::kRevisit;
                   s->revisit_segment = 1;  // itself
                 })),
                 {"path.segments[1]", "revisit_segment = 1"});
}

TEST(PathConfig, NonPositiveRadiusNamesIndexAndField) {
  for (const Kind kind : {Kind::kArc, Kind::kCircle, Kind::kFigureEight}) {
    for (const double radius : {0.0, -1.0}) {
      const std::string error = ErrorOf(TwoSegments([&](PathSegment* s) {
        s->kind = kind;
        s->radius_m = radius;
        s->angle_rad = 1.0;
      }));
      ExpectMentions(error, {"path.segments[1]", "radius_m"});
    }
  }
}

TEST(PathConfig, OtherBadSegmentsNameTheirField) {
  ExpectMentions(ErrorOf(TwoSegments([](PathSegment* s) { s->kind = Kind::kStop; s->duration_s = 0; })),
                 {"path.segments[1] (stop)", "duration_s"});
  ExpectMentions(ErrorOf(TwoSegments([](PathSegment* s) { s->kind = Kind::kTurnInPlace; })),
                 {"path.segments[1] (turn_in_place)", "angle_rad"});
  ExpectMentions(ErrorOf(TwoSegments([](PathSegment* s) { s->kind = Kind::kLine; s->to = {2.0, 0.0}; })),
                 {"path.segments[1] (line)", "to = (2, 0)"});
  ExpectMentions(ErrorOf(TwoSegments([](PathSegment* s) { s->kind = Kind::kWaypoints; })),
                 {"path.segments[1] (waypoints)", "waypoints"});
}

TEST(PathConfig, GeometricFailuresNameTheSegment) {
  ExpectMentions(ErrorOf(TwoSegments([](PathSegment* s) {
                   s->kind = Kind::kCircle;
                   s->center = {2.5, 0.0};
                   s->radius_m = 1.0;
                 })),
                 {"path.segments[1] (circle)", "inside the circle"});
  ExpectMentions(ErrorOf(TwoSegments([](PathSegment* s) {
                   s->kind = Kind::kLine;
                   s->to = {20.0, 0.0};
                 })),
                 {"path.segments[1] (line)", "leaves the terrain"});
  PathConfig config = TwoSegments([](PathSegment* s) {
    s->kind = Kind::kRevisit;
    s->revisit_segment = 0;
  });
  config.segments[0].kind = Kind::kArc;
  config.segments[0].radius_m = 1.0;
  config.segments[0].angle_rad = 1.0;
  config.segments[1].lateral_offset_m = 1.5;  // through the arc's centre
  ExpectMentions(ErrorOf(config), {"path.segments[1] (revisit)", "lateral_offset_m"});
}

}  // namespace
}  // namespace regolith::sim
