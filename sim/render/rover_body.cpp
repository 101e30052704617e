#include "sim/render/rover_body.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "terrain/validation.h"

namespace regolith::sim {

namespace {

constexpr int kWheelSides = 24;

/// Appends an axis-aligned box [lo, hi] with outward (counter-clockwise) faces.
void AddBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, terrain::Mesh* mesh) {
  const int b = static_cast<int>(mesh->vertices.size());
  for (int k = 0; k < 8; ++k)  // bit 0: x, bit 1: y, bit 2: z
    mesh->vertices.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
  // Each face as a quad (a, b, c, d) counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6},   // z-, z+
                           {0, 1, 5, 4}, {2, 6, 7, 3},   // y-, y+
                           {0, 4, 6, 2}, {1, 3, 7, 5}};  // x-, x+
  for (const auto& q : quads) {
    mesh->triangles.emplace_back(b + q[0], b + q[1], b + q[2]);
    mesh->triangles.emplace_back(b + q[0], b + q[2], b + q[3]);
  }
}

/// Appends a closed wheel: a kWheelSides-gon prism about the body's y axis through `centre`.
void AddWheel(const Eigen::Vector3f& centre, float radius, float width, terrain::Mesh* mesh) {
  const int b = static_cast<int>(mesh->vertices.size());
  const float y0 = centre.y() - 0.5f * width, y1 = centre.y() + 0.5f * width;
  for (int k = 0; k < kWheelSides; ++k) {
    const float a = 2.0f * static_cast<float>(M_PI) * k / kWheelSides;
    const float x = centre.x() + radius * std::cos(a), z = centre.z() + radius * std::sin(a);
    mesh->vertices.emplace_back(x, y0, z);  // b + 2k
    mesh->vertices.emplace_back(x, y1, z);  // b + 2k + 1
  }
  const int c0 = b + 2 * kWheelSides, c1 = c0 + 1;  // the two hub centres
  mesh->vertices.emplace_back(centre.x(), y0, centre.z());
  mesh->vertices.emplace_back(centre.x(), y1, centre.z());
  for (int k = 0; k < kWheelSides; ++k) {
    const int i0 = b + 2 * k, i1 = i0 + 1, j0 = b + 2 * ((k + 1) % kWheelSides), j1 = j0 + 1;
    // The angle runs from +x towards +z: the tread faces outward as (i0, j1, j0) and (i0, i1, j1),
    // the -y cap (seen from -y) as (c0, i0, j0), the +y cap as (c1, j1, i1).
    mesh->triangles.emplace_back(i0, j1, j0);
    mesh->triangles.emplace_back(i0, i1, j1);
    mesh->triangles.emplace_back(c0, i0, j0);
    mesh->triangles.emplace_back(c1, j1, i1);
  }
}

}  // namespace

bool RoverBodyConfig::IsValid(std::string* why) const {
  if (!terrain::config::Validate(*this, why)) return false;
  if (!(wheel_width_m < chassis_length_m)) {
    std::ostringstream os;
    os << "wheel_width_m: " << wheel_width_m << " must be below chassis_length_m (" << chassis_length_m << ")";
    return terrain::Fail(why, os.str());
  }
  if (!(track_rim_m < 0.5 * wheel_width_m)) {
    std::ostringstream os;
    os << "track_rim_m: " << track_rim_m << " must be below half the wheel width (" << 0.5 * wheel_width_m << ")";
    return terrain::Fail(why, os.str());
  }
  return true;
}

TrackShape RoverBodyConfig::Shape() const {
  TrackShape s;
  s.depth_m = static_cast<float>(track_depth_m);
  s.rim_m = static_cast<float>(track_rim_m);
  s.grouser_m = static_cast<float>(grouser_height_m);
  s.grouser_spacing_m = static_cast<float>(grouser_spacing_m);
  s.albedo_factor = static_cast<float>(track_albedo_factor);
  return s;
}

terrain::Mesh BuildRoverMesh(const RoverBodyConfig& c, const RoverMount& mount) {
  terrain::Mesh mesh;
  const Eigen::Vector3f half_chassis(0.5f * c.chassis_length_m, 0.5f * c.chassis_width_m, 0.5f * c.chassis_height_m);
  AddBox(-half_chassis, half_chassis, &mesh);
  const float r = static_cast<float>(c.wheel_radius_m), w = static_cast<float>(c.wheel_width_m);
  for (const Eigen::Vector3d& contact : mount.wheel_contacts_body) {
    const Eigen::Vector3f hub = contact.cast<float>() + Eigen::Vector3f(0.0f, 0.0f, r);
    AddWheel(hub, r, w, &mesh);
    // A strut from the hub's inner face to the chassis side (nothing when the wheel is under it).
    const float inner = hub.y() > 0.0f ? hub.y() - 0.5f * w : hub.y() + 0.5f * w;
    const float side = hub.y() > 0.0f ? half_chassis.y() : -half_chassis.y();
    const float s = 0.25f * r;  // strut section half-width
    if (std::abs(inner) > std::abs(side)) {
      const float z_top = std::max(hub.z() + s, 0.0f);
      AddBox(Eigen::Vector3f(hub.x() - s, std::min(inner, side), hub.z() - s),
             Eigen::Vector3f(hub.x() + s, std::max(inner, side), z_top), &mesh);
    }
  }
  const Eigen::Vector3f head = (0.5 * (mount.left_camera_body + mount.right_camera_body)).cast<float>();
  const float hs = 0.5f * static_cast<float>(c.head_size_m);
  const float half_width = 0.5f * static_cast<float>((mount.left_camera_body - mount.right_camera_body).norm()) + hs;
  AddBox(Eigen::Vector3f(head.x() - hs, head.y() - half_width, head.z() - hs),
         Eigen::Vector3f(head.x() + hs, head.y() + half_width, head.z() + hs), &mesh);
  const float m = 0.5f * static_cast<float>(c.mast_width_m);
  if (head.z() - hs > half_chassis.z())  // the mast from the chassis top to the head
    AddBox(Eigen::Vector3f(head.x() - m, head.y() - m, half_chassis.z()),
           Eigen::Vector3f(head.x() + m, head.y() + m, head.z() - hs), &mesh);
  return mesh;
}

BoundingSphere BoundingSphereOf(const terrain::Mesh& mesh) {
  BoundingSphere s;
  if (mesh.vertices.empty()) return s;
  Eigen::Vector3f lo = mesh.vertices[0], hi = lo;
  for (const Eigen::Vector3f& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  s.centre = 0.5f * (lo + hi);
  for (const Eigen::Vector3f& v : mesh.vertices) s.radius = std::max(s.radius, (v - s.centre).norm());
  s.radius *= 1.0001f;
  return s;
}

}  // namespace regolith::sim
