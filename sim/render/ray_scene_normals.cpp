// Smooth shading normals of RayScene (issue 12): Embree's geometric normal is constant per
// triangle, so a low sun shows every 2 cm grid triangle as lit or black. The ground interpolates
// the heightfield's vertex slopes bilinearly at the hit point; rocks interpolate per-corner
// vertex normals with the hit's barycentrics, smoothing across edges below the crease angle
// only (the fracture faces of broken rock stay sharp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/render/ray_scene_impl.h"

namespace regolith::sim {

namespace {

constexpr float kCreaseCos = 0.766f;  // cos 40°: faces meeting at a sharper angle are not blended

/// Angle-weighted normals (Thürmer & Wüthrich 1998: independent of how the surface is cut into
/// triangles) of the faces around each corner that lie within the crease angle of the corner's
/// own face; object space, unit length, indexed 3·triangle + corner.
std::vector<Eigen::Vector3f> CornerNormals(const terrain::Mesh& mesh) {
  const size_t nt = mesh.triangles.size();
  std::vector<Eigen::Vector3f> unit(nt);
  std::vector<Eigen::Vector3f> angle(nt);  // interior angle at each of the three corners [rad]
  std::vector<std::vector<std::pair<int, int>>> corners_of_vertex(mesh.vertices.size());  // (face, corner)
  for (size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3i& f = mesh.triangles[t];
    const Eigen::Vector3f p[3] = {mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]};
    const Eigen::Vector3f cross = (p[1] - p[0]).cross(p[2] - p[0]);
    const float len = cross.norm();
    unit[t] = len > 0.0f ? Eigen::Vector3f(cross / len) : Eigen::Vector3f::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      angle[t][k] = std::atan2(a.cross(b).norm(), a.dot(b));
      corners_of_vertex[f[k]].emplace_back(static_cast<int>(t), k);
    }
  }
  std::vector<Eigen::Vector3f> corners(3 * nt);
  for (size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (const auto& [o, c] : corners_of_vertex[mesh.triangles[t][k]])
        if (unit[o].dot(unit[t]) >= kCreaseCos) sum += angle[o][c] * unit[o];
      const float len = sum.norm();
      corners[3 * t + k] = len > 0.0f ? Eigen::Vector3f(sum / len) : unit[t];
    }
  return corners;
}

}  // namespace

void RayScene::Impl::BuildRockNormals(const terrain::Terrain& terrain) {
  for (const terrain::Mesh& mesh : terrain.rock_prototypes) corner_normals.push_back(CornerNormals(mesh));
  for (const terrain::RockInstance& rock : terrain.rocks) rock_prototype.push_back(rock.prototype);
}

void RayScene::Impl::AttachFarField(const terrain::Mesh& ring, size_t border) {
  far_field_corners = CornerNormals(ring);
  // On the tile's border loop (MakeFarField) the normals are the ground's own, so that shading
  // has no seam where the tile ends.
  for (size_t t = 0; t < ring.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = ring.triangles[t][k];
      if (static_cast<size_t>(v) < border)
        far_field_corners[3 * t + k] = GroundNormal(ring.vertices[v].x(), ring.vertices[v].y());
    }
}

Eigen::Vector3f RayScene::Impl::FarFieldNormal(unsigned prim, float u, float v) const {
  const Eigen::Vector3f* c = far_field_corners.data() + 3 * static_cast<size_t>(prim);
  return (1.0f - u - v) * c[0] + u * c[1] + v * c[2];
}

void RayScene::Impl::BuildGroundSlopes(const terrain::Heightfield& hf) {
  grid_nx = hf.nx;
  grid_ny = hf.ny;
  grid_origin_x = static_cast<float>(hf.origin_x_m);
  grid_origin_y = static_cast<float>(hf.origin_y_m);
  grid_inv_res = static_cast<float>(1.0 / hf.resolution_m);
  ground_slope.resize(2 * static_cast<size_t>(hf.nx) * hf.ny);
  const float inv_res = static_cast<float>(1.0 / hf.resolution_m);
  for (int iy = 0; iy < hf.ny; ++iy)
    for (int ix = 0; ix < hf.nx; ++ix) {
      // Central differences inside, one-sided on the border.
      const int x0 = std::max(ix - 1, 0), x1 = std::min(ix + 1, hf.nx - 1);
      const int y0 = std::max(iy - 1, 0), y1 = std::min(iy + 1, hf.ny - 1);
      float* s = ground_slope.data() + 2 * (static_cast<size_t>(iy) * hf.nx + ix);
      s[0] = (hf.At(x1, iy) - hf.At(x0, iy)) * inv_res / static_cast<float>(x1 - x0);
      s[1] = (hf.At(ix, y1) - hf.At(ix, y0)) * inv_res / static_cast<float>(y1 - y0);
    }
}

Eigen::Vector3f RayScene::Impl::GroundNormal(float x, float y) const {
  const float u = std::clamp((x - grid_origin_x) * grid_inv_res, 0.0f, static_cast<float>(grid_nx - 1));
  const float v = std::clamp((y - grid_origin_y) * grid_inv_res, 0.0f, static_cast<float>(grid_ny - 1));
  const int ix = std::min(static_cast<int>(u), grid_nx - 2), iy = std::min(static_cast<int>(v), grid_ny - 2);
  const float fx = u - ix, fy = v - iy;
  const float* p = ground_slope.data() + 2 * (static_cast<size_t>(iy) * grid_nx + ix);
  const float* q = p + 2 * static_cast<size_t>(grid_nx);
  const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  const float sx = w00 * p[0] + w10 * p[2] + w01 * q[0] + w11 * q[2];
  const float sy = w00 * p[1] + w10 * p[3] + w01 * q[1] + w11 * q[3];
  return Eigen::Vector3f(-sx, -sy, 1.0f).normalized();
}

Eigen::Vector3f RayScene::Impl::RockNormal(int32_t rock, unsigned prim, float u, float v) const {
  const Eigen::Vector3f* c = corner_normals[rock_prototype[rock]].data() + 3 * static_cast<size_t>(prim);
  // Embree's barycentrics: p = (1 - u - v)·v0 + u·v1 + v·v2.
  return rock_normal_matrix[rock] * ((1.0f - u - v) * c[0] + u * c[1] + v * c[2]);
}

}  // namespace regolith::sim
