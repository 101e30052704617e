#pragma once
// A triangle mesh in single precision, the unit the raytracer and the PLY writer consume.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace regolith::terrain {

struct Mesh {
  std::vector<Eigen::Vector3f> vertices;   ///< positions [m], in the mesh's own frame
  std::vector<Eigen::Vector3i> triangles;  ///< counter-clockwise seen from outside (normal = (b-a)x(c-a))
};

}  // namespace regolith::terrain
