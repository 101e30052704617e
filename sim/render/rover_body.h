#pragma once
// The rover in the world (issue 33, item 4): its chassis, four wheels on struts, a mast and the
// stereo head as a closed triangle mesh in the body frame (x forward, y left, z up; the origin
// body_height_m above the ground), so that it casts its shadow onto the terrain. Under a low sun
// behind the rover that shadow lies in the cameras' view and moves with them: a known failure of
// planetary visual odometry (features on the shadow's edge move with the rover, not the ground).
// The cameras do not see the body itself (it lies below the field of view of a forward mast
// camera); only the sun's rays test it (RayScene::OccludedByRover16, render_view.cpp).
#include <Eigen/Geometry>

#include <array>
#include <string>

#include "sim/render/wheel_tracks.h"
#include "terrain/config_fields.h"
#include "terrain/mesh.h"

namespace regolith::sim {

/// `render.rover`: the body's dimensions. The wheels stand on the path's footprint (wheelbase,
/// track, body height) and the head around the cameras, so only the parts' own sizes are here.
struct RoverBodyConfig {
  bool shadow = false;              ///< the body casts its shadow (sun rays test the mesh)
  double chassis_length_m = 0.7;    ///< along x [m]
  double chassis_width_m = 0.45;    ///< along y [m]
  double chassis_height_m = 0.2;    ///< along z, centred on the body origin [m]
  double wheel_radius_m = 0.13;     ///< [m]
  double wheel_width_m = 0.1;       ///< [m]
  double mast_width_m = 0.05;       ///< square mast section [m]
  double head_size_m = 0.08;        ///< depth and height of the stereo head; its width is the baseline + this [m]
  /// Wheel tracks (wheel_tracks.h): ruts pressed on the first pass, seen on revisits. The values
  /// are assumptions for loose soil and MER-class wheels (0.26 m, ~30 grousers), not measurements.
  bool tracks = false;              ///< the wheels leave ruts where they passed
  double track_depth_m = 0.01;      ///< rut depth (shading only: depth images keep the heightfield) [m]
  double track_rim_m = 0.015;       ///< width of the rut's sloped rims [m]
  double track_albedo_factor = 0.8; ///< albedo of the compacted soil / the undisturbed one's [-]
  double grouser_spacing_m = 0.03;  ///< distance between grouser marks along the track [m]
  double grouser_height_m = 0.003;  ///< height of the grouser marks [m]
  template <class V>
  void VisitFields(V& v) {
    using terrain::config::Bound;
    v.Flag("shadow", shadow, "the rover body, wheels and mast cast their shadow onto the terrain");
    v.Num("chassis_length_m", chassis_length_m, "m", Bound::Positive(), "chassis box along the body's x");
    v.Num("chassis_width_m", chassis_width_m, "m", Bound::Positive(), "chassis box along the body's y");
    v.Num("chassis_height_m", chassis_height_m, "m", Bound::Positive(), "chassis box along z, centred on the body origin");
    v.Num("wheel_radius_m", wheel_radius_m, "m", Bound::Positive(), "wheels stand on the path's footprint");
    v.Num("wheel_width_m", wheel_width_m, "m", Bound::Positive(), "wheel width");
    v.Num("mast_width_m", mast_width_m, "m", Bound::Positive(), "square mast section, from the chassis to the head");
    v.Num("head_size_m", head_size_m, "m", Bound::Positive(), "stereo head depth and height (width: baseline + this)");
    v.Flag("tracks", tracks, "the wheels press ruts into the ground where they pass, seen on revisits (shading only)");
    v.Num("track_depth_m", track_depth_m, "m", Bound::Closed(0.0, 0.1), "rut depth (shading only; depth images keep the heightfield)");
    v.Num("track_rim_m", track_rim_m, "m", Bound::NonNegative(), "width of the rut's sloped rims (< half the wheel width)");
    v.Num("track_albedo_factor", track_albedo_factor, "-", Bound::Closed(0.1, 2.0), "albedo of the compacted soil / the undisturbed one's");
    v.Num("grouser_spacing_m", grouser_spacing_m, "m", Bound::Positive(), "distance between grouser marks along the track");
    v.Num("grouser_height_m", grouser_height_m, "m", Bound::Closed(0.0, 0.05), "height of the grouser marks (0 = none)");
  }
  TrackShape Shape() const;  ///< the track fields as the shader takes them
  bool IsValid(std::string* why) const;  ///< bounds; the wheel fits under the chassis top
};

/// Where the parts go, in the body frame: the wheels' ground contacts (the path's footprint,
/// sim::motion::WheelContactsBody) and the two camera centres (the rig's true geometry).
struct RoverMount {
  std::array<Eigen::Vector3d, 4> wheel_contacts_body;
  Eigen::Vector3d left_camera_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d right_camera_body = Eigen::Vector3d::Zero();
};

/// The body as closed, outward-oriented parts (boxes and 24-sided wheels) in one mesh [m, body frame].
terrain::Mesh BuildRoverMesh(const RoverBodyConfig& config, const RoverMount& mount);

/// A sphere containing every vertex: the cheap test before a ray goes to Embree.
struct BoundingSphere {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  float radius = 0.0f;
};
BoundingSphere BoundingSphereOf(const terrain::Mesh& mesh);

/// True when the ray o + t·d (t > 0, d unit) passes within the sphere.
inline bool RayMeetsSphere(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const BoundingSphere& s) {
  const Eigen::Vector3f oc = s.centre - o;
  const float t = oc.dot(d);
  const float r2 = s.radius * s.radius;
  if (t < 0.0f) return oc.squaredNorm() <= r2;
  return oc.squaredNorm() - t * t <= r2;
}

}  // namespace regolith::sim
