#pragma once
// sim::RayScene: the ONLY owner of Embree (device, scenes, geometry) in regolith. DESIGN.md §4 sim/.
// The heightfield is one Embree grid geometry, rock prototypes are scenes instanced directly under
// the root (Debian's Embree supports one instance level), lab walls and the far-field ring are
// triangle meshes.
// Rays go in and out as 16-wide SoA packets of plain floats so no Embree type leaks out.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>

#include "sim/render/camera.h"
#include "terrain/terrain.h"

namespace regolith::sim {

constexpr int kPacketSize = 16;

/// 16 rays, structure of arrays; a lane takes part when valid[i] == -1 (Embree convention).
struct alignas(64) RayPacket16 {
  float ox[kPacketSize], oy[kPacketSize], oz[kPacketSize];  ///< origin, world [m]
  float dx[kPacketSize], dy[kPacketSize], dz[kPacketSize];  ///< direction, any length
  float tnear[kPacketSize], tfar[kPacketSize];              ///< interval in units of |d|
  int32_t valid[kPacketSize];                                ///< -1 active, 0 inactive
};

/// Closest hits of a RayPacket16. Both normals face the ray's origin.
struct alignas(64) HitPacket16 {
  float t[kPacketSize];                                     ///< hit parameter; +inf = miss
  float nx[kPacketSize], ny[kPacketSize], nz[kPacketSize];  ///< unit geometric normal, world
  /// Unit smooth shading normal, world: ground from the bilinear vertex normals of the
  /// heightfield at the hit point, rocks from their vertex normals interpolated with the hit's
  /// barycentrics (creases above 40° kept sharp), the far field likewise from its own corner
  /// normals, walls = the geometric normal.
  float sx[kPacketSize], sy[kPacketSize], sz[kPacketSize];
  int32_t rock[kPacketSize];                                ///< index in Terrain::rocks, -1 = none
  /// Triangle and Embree barycentrics (p = (1-u-v)·v0 + u·v1 + v·v2) of far-field hits only.
  int32_t far_prim[kPacketSize];                            ///< far-field triangle, -1 = not the far field
  float far_u[kPacketSize], far_v[kPacketSize];
  uint8_t semantic[kPacketSize];                            ///< terrain::SurfaceId, 0 = nothing
};

/// Sets flush-to-zero / denormals-are-zero for the scope (Embree's advice for render threads).
class ScopedFlushDenormals {
 public:
  ScopedFlushDenormals();
  ~ScopedFlushDenormals();
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;

 private:
  unsigned int saved_ftz_, saved_daz_;
};

class RayScene {
 public:
  /// Builds the BVHs. The terrain must outlive the scene only during construction. A non-empty
  /// rover_body (body frame, rover_body.h) goes into a scene of its own for OccludedByRover16.
  explicit RayScene(const terrain::Terrain& terrain, const terrain::Mesh& rover_body = terrain::Mesh{});
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// Closest hit per active lane. coherent = rays from one camera (primary rays).
  void Intersect16(const RayPacket16& rays, HitPacket16* hits, bool coherent) const;
  /// occluded[i] = 1 when active lane i hits anything in (tnear, tfar); inactive lanes give 0.
  /// `coherent` is accepted for symmetry but ignored (see the .cpp: Embree's coherent occlusion
  /// path stalls on instanced scenes).
  void Occluded16(const RayPacket16& rays, uint8_t occluded[kPacketSize], bool coherent) const;

  /// occluded[i] = 1 when active lane i, its origin and direction in the rover's body frame, hits
  /// the rover body in (tnear, tfar); all 0 without a rover body.
  void OccludedByRover16(const RayPacket16& rays_body, uint8_t occluded[kPacketSize]) const;
  bool has_rover() const;

  /// Baseline for the benchmark: primary rays of a pinhole camera (distortion ignored) and one
  /// shadow ray towards sun_dir per hit, in 8x8 tiles of 16-wide packets through bare
  /// rtcIntersect16/rtcOccluded16, no shading. Returns the number of lit hits (a checksum).
  int64_t CastBare(const Eigen::Isometry3d& T_world_cam, const PinholeCamera& camera,
                   const Eigen::Vector3f& sun_dir) const;

  int64_t ground_triangles() const;  ///< triangles of the heightfield
  int64_t rock_instances() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace regolith::sim
