#pragma once
// Wheel tracks (issue 33, item 4): the ruts the rover's wheels press into the ground, there from
// the moment a wheel passed, so that a revisit or a crossing sees its own earlier tracks. Each
// wheel's path is a chain of segments stamped with the time the wheel crossed them; a ground
// point lies in a track when it is within half a wheel width of a segment crossed before `now`.
// The first pass makes the rut (the earliest segment counts). A track changes shading only: the
// albedo of compacted soil and the normal of the rut's rims and the grouser marks; the geometry
// (and so depth and cast shadows) stays the heightfield's (the ruts are ~1 cm deep).
#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace regolith::sim {

/// One wheel's contact moving from a to b, crossing a at t_s and b at t_end_s (linear between);
/// s_m = the wheel's path length at a.
struct TrackSegment {
  Eigen::Vector2f a = Eigen::Vector2f::Zero(), b = Eigen::Vector2f::Zero();  ///< world xy [m]
  float t_s = 0.0f;      ///< sequence time at a [s]
  float t_end_s = 0.0f;  ///< sequence time at b [s]
  float s_m = 0.0f;      ///< path length of this wheel at a [m]
};

/// One wheel's contact at one time.
struct TrackSample {
  Eigen::Vector2f xy = Eigen::Vector2f::Zero();  ///< world [m]
  float t_s = 0.0f;                              ///< [s]
};

/// One wheel's samples (in time order) as few segments: a chord is extended while every sample it
/// spans lies within tolerance_m of it and it is at most max_length_m long.
std::vector<TrackSegment> SimplifyTrack(const std::vector<TrackSample>& samples, float tolerance_m = 0.001f,
                                        float max_length_m = 0.5f);

/// Where p lies in the earliest track crossed before a time.
struct TrackPoint {
  float t_s = 0.0f;      ///< when the wheel passed [s]
  float lateral_m = 0.0f;  ///< signed distance from the track's centre line, + to the left [m]
  float along_m = 0.0f;  ///< the wheel's path length at p's foot point [m]
  Eigen::Vector2f dir = Eigen::Vector2f::UnitX();  ///< unit direction of travel
};

class WheelTracks {
 public:
  /// width_m: the wheel's width (the rut's). Segments shorter than 0.1 mm are skipped.
  WheelTracks(std::vector<TrackSegment> segments, float width_m);
  /// True when (x, y) lies in a track whose wheel passed its foot point before now_s; the
  /// earliest such in *point.
  bool At(float x, float y, float now_s, TrackPoint* point) const;
  float width_m() const { return width_m_; }

 private:
  static constexpr float kCell = 0.25f;  // hash grid cell side [m]
  struct Chord {
    TrackSegment s;
    Eigen::Vector2f dir;  // unit, a -> b
    float len;            // |b - a| [m]
  };
  std::vector<Chord> chords_;
  float width_m_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;  // cell key -> segment indices
  static uint64_t Key(int64_t ix, int64_t iy) { return (static_cast<uint64_t>(ix) << 32) ^ static_cast<uint32_t>(iy); }
};

/// The tracks of several wheels, each given as its samples in time order (SimplifyTrack each).
std::shared_ptr<const WheelTracks> TracksOfWheels(const std::vector<std::vector<TrackSample>>& wheels, float width_m);

/// The shading a track gives, from the rut's profile: across the track a flat bottom depth_m
/// deep whose rims rise over rim_m to the surface, along it grouser marks of height grouser_m
/// every grouser_spacing_m (faded out where the shading footprint exceeds a quarter spacing).
struct TrackShape {
  float depth_m = 0.01f;
  float rim_m = 0.015f;
  float grouser_m = 0.003f;
  float grouser_spacing_m = 0.04f;
  float albedo_factor = 0.8f;
};

/// Height gradient (dz/dx, dz/dy) of the rut at a point of the track, for footprint_m.
Eigen::Vector2f TrackSlope(const TrackShape& shape, float width_m, const TrackPoint& p, float footprint_m);

}  // namespace regolith::sim
