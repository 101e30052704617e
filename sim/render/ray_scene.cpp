#include "sim/render/ray_scene.h"
#include "sim/render/ray_scene_impl.h"
#include "terrain/far_field.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace regolith::sim {

namespace {

constexpr unsigned int kGroundGeomId = 0;
constexpr int kMaxGridSide = 4096;  // vertices per grid primitive side (Embree allows 32767)

void OnEmbreeError(void* user, RTCError code, const char* message) {
  auto* sink = static_cast<RaySceneErrorSink*>(user);
  std::lock_guard<std::mutex> lock(sink->mutex);
  if (sink->first.empty()) sink->first = "embree error " + std::to_string(code) + ": " + message;
  std::cerr << "regolith: embree error " << code << ": " << message << "\n";
}

void AttachGround(RTCDevice device, RTCScene root, const terrain::Heightfield& hf) {
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_GRID);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
      static_cast<size_t>(hf.nx) * hf.ny));
  for (int iy = 0; iy < hf.ny; ++iy) {
    for (int ix = 0; ix < hf.nx; ++ix) {
      float* p = v + 3 * (static_cast<size_t>(iy) * hf.nx + ix);
      p[0] = static_cast<float>(hf.origin_x_m + ix * hf.resolution_m);
      p[1] = static_cast<float>(hf.origin_y_m + iy * hf.resolution_m);
      p[2] = hf.At(ix, iy);
    }
  }
  // Tiles of at most kMaxGridSide vertices that share their border rows/columns.
  std::vector<RTCGrid> grids;
  for (int y0 = 0; y0 < hf.ny - 1; y0 += kMaxGridSide - 1) {
    for (int x0 = 0; x0 < hf.nx - 1; x0 += kMaxGridSide - 1) {
      RTCGrid g;
      g.startVertexID = static_cast<unsigned>(y0 * hf.nx + x0);
      g.stride = static_cast<unsigned>(hf.nx);
      g.width = static_cast<unsigned short>(std::min(kMaxGridSide, hf.nx - x0));
      g.height = static_cast<unsigned short>(std::min(kMaxGridSide, hf.ny - y0));
      grids.push_back(g);
    }
  }
  auto* gb = static_cast<RTCGrid*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_GRID, 0, RTC_FORMAT_GRID, sizeof(RTCGrid), grids.size()));
  std::copy(grids.begin(), grids.end(), gb);
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(root, geom, kGroundGeomId);
  rtcReleaseGeometry(geom);
}

RTCGeometry NewTriangleGeometry(RTCDevice device, const terrain::Mesh& mesh) {
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.vertices[i][k];
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
  rtcCommitGeometry(geom);
  return geom;
}

}  // namespace

ScopedFlushDenormals::ScopedFlushDenormals()
    : saved_ftz_(_MM_GET_FLUSH_ZERO_MODE()), saved_daz_(_MM_GET_DENORMALS_ZERO_MODE()) {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

ScopedFlushDenormals::~ScopedFlushDenormals() {
  _MM_SET_FLUSH_ZERO_MODE(saved_ftz_);
  _MM_SET_DENORMALS_ZERO_MODE(saved_daz_);
}

void RayScene::Impl::AttachRocks(const terrain::Terrain& terrain) {
  for (const terrain::Mesh& mesh : terrain.rock_prototypes) {
    RTCScene s = rtcNewScene(device);
    rtcSetSceneBuildQuality(s, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry g = NewTriangleGeometry(device, mesh);
    rtcAttachGeometry(s, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(s);
    prototypes.push_back(s);
  }
  rock_normal_matrix.reserve(terrain.rocks.size());
  for (size_t i = 0; i < terrain.rocks.size(); ++i) {
    const terrain::RockInstance& rock = terrain.rocks[i];
    if (rock.prototype < 0 || rock.prototype >= static_cast<int>(prototypes.size()))
      throw std::invalid_argument("RayScene: rock " + std::to_string(i) + " has prototype " +
                                  std::to_string(rock.prototype) + ", only " +
                                  std::to_string(prototypes.size()) + " exist");
    RTCGeometry inst = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, prototypes[rock.prototype]);
    const Eigen::Matrix<float, 3, 4> m = rock.T_world_rock.matrix().topRows<3>();  // column-major
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m.data());
    rtcCommitGeometry(inst);
    const unsigned id = rtcAttachGeometry(root, inst);
    rtcReleaseGeometry(inst);
    SetGeom(id, terrain::SurfaceId::kRock, static_cast<int32_t>(i));
    rock_normal_matrix.push_back(rock.T_world_rock.linear().inverse().transpose());
  }
}

RayScene::RayScene(const terrain::Terrain& terrain, const terrain::Mesh& rover_body) : impl_(std::make_unique<Impl>()) {
  const terrain::Heightfield& hf = terrain.height;
  if (hf.nx < 2 || hf.ny < 2 || hf.z.size() != static_cast<size_t>(hf.nx) * hf.ny)
    throw std::invalid_argument("RayScene: heightfield must be at least 2x2 with nx*ny heights, got " +
                                std::to_string(hf.nx) + "x" + std::to_string(hf.ny));
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("RayScene: rtcNewDevice failed");
  rtcSetDeviceErrorFunction(impl_->device, OnEmbreeError, &impl_->errors);
  impl_->root = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->root, RTC_SCENE_FLAG_ROBUST);  // watertight: no ray slips between two grid cells
  AttachGround(impl_->device, impl_->root, hf);
  impl_->SetGeom(kGroundGeomId, terrain::SurfaceId::kGround, -1);
  impl_->ground_triangles = 2LL * (hf.nx - 1) * (hf.ny - 1);
  impl_->BuildGroundSlopes(hf);  // before the far field, whose seam takes the ground's normals
  if (!terrain.walls.triangles.empty()) {
    RTCGeometry g = NewTriangleGeometry(impl_->device, terrain.walls);
    const unsigned id = rtcAttachGeometry(impl_->root, g);
    rtcReleaseGeometry(g);
    impl_->SetGeom(id, terrain::SurfaceId::kWall, -1);
  }
  if (!terrain.far_field.triangles.empty()) {
    RTCGeometry g = NewTriangleGeometry(impl_->device, terrain.far_field);
    impl_->far_field_geom = rtcAttachGeometry(impl_->root, g);
    rtcReleaseGeometry(g);
    impl_->SetGeom(impl_->far_field_geom, terrain::SurfaceId::kFarField, -1);
    impl_->AttachFarField(terrain.far_field, terrain::FarFieldBorderVertices(terrain.height));
  }
  impl_->AttachRocks(terrain);
  impl_->BuildRockNormals(terrain);
  rtcCommitScene(impl_->root);
  if (!rover_body.triangles.empty()) {
    impl_->rover = rtcNewScene(impl_->device);
    RTCGeometry g = NewTriangleGeometry(impl_->device, rover_body);
    rtcAttachGeometry(impl_->rover, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(impl_->rover);
  }
  impl_->ThrowOnError("build");
}

RayScene::~RayScene() = default;

int64_t RayScene::ground_triangles() const { return impl_->ground_triangles; }
int64_t RayScene::rock_instances() const { return static_cast<int64_t>(impl_->rock_normal_matrix.size()); }

namespace {

// Inactive lanes get a harmless ray: Debian's Embree 3.13 (assertions on) checks every lane of an
// AVX2 hybrid packet, active or not, and aborts on an inactive one that holds a miss's 1e30 origin.
void ToEmbree(const RayPacket16& in, RTCRay16* r) {
  for (int i = 0; i < kPacketSize; ++i) {
    const bool on = in.valid[i] != 0;
    r->org_x[i] = on ? in.ox[i] : 0.0f;
    r->org_y[i] = on ? in.oy[i] : 0.0f;
    r->org_z[i] = on ? in.oz[i] : 0.0f;
    r->dir_x[i] = on ? in.dx[i] : 0.0f;
    r->dir_y[i] = on ? in.dy[i] : 0.0f;
    r->dir_z[i] = on ? in.dz[i] : 1.0f;
    r->tnear[i] = on ? in.tnear[i] : 0.0f;
    r->tfar[i] = on ? in.tfar[i] : 0.0f;
    r->time[i] = 0.0f;
    r->mask[i] = 0xFFFFFFFFu;
    r->id[i] = static_cast<unsigned>(i);
    r->flags[i] = 0;
  }
}

}  // namespace

void RayScene::Intersect16(const RayPacket16& rays, HitPacket16* hits, bool coherent) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  alignas(64) RTCRayHit16 rh;
  ToEmbree(rays, &rh.ray);
  for (int i = 0; i < kPacketSize; ++i) {
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(rays.valid, impl_->root, &context, &rh);
  constexpr float kInf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < kPacketSize; ++i) {
    const unsigned inst = rh.hit.instID[0][i], geom = rh.hit.geomID[i];
    if (rays.valid[i] == 0 || geom == RTC_INVALID_GEOMETRY_ID) {
      hits->t[i] = kInf;
      hits->semantic[i] = 0;
      hits->rock[i] = -1;
      hits->far_prim[i] = -1;
      hits->nx[i] = hits->ny[i] = hits->sx[i] = hits->sy[i] = 0.0f;
      hits->nz[i] = hits->sz[i] = 1.0f;
      continue;
    }
    const unsigned root_id = inst != RTC_INVALID_GEOMETRY_ID ? inst : geom;
    Eigen::Vector3f n(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]);
    const int32_t rock = impl_->rock_of_geom[root_id];
    if (rock >= 0) n = impl_->rock_normal_matrix[rock] * n;  // Ng is in the instance's object space
    n.normalize();
    if (n.x() * rays.dx[i] + n.y() * rays.dy[i] + n.z() * rays.dz[i] > 0.0f) n = -n;
    const float t = rh.ray.tfar[i];
    Eigen::Vector3f s = n;
    hits->far_prim[i] = -1;
    if (rock >= 0) {
      s = impl_->RockNormal(rock, rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i]).normalized();
    } else if (root_id == kGroundGeomId) {
      s = impl_->GroundNormal(rays.ox[i] + t * rays.dx[i], rays.oy[i] + t * rays.dy[i]);
    } else if (root_id == impl_->far_field_geom) {
      s = impl_->FarFieldNormal(rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i]).normalized();
      hits->far_prim[i] = static_cast<int32_t>(rh.hit.primID[i]);
      hits->far_u[i] = rh.hit.u[i];
      hits->far_v[i] = rh.hit.v[i];
    }
    if (s.dot(n) < 0.0f) s = -s;  // on the side the ray came from, as n
    hits->t[i] = t;
    hits->nx[i] = n.x();
    hits->ny[i] = n.y();
    hits->nz[i] = n.z();
    hits->sx[i] = s.x();
    hits->sy[i] = s.y();
    hits->sz[i] = s.z();
    hits->rock[i] = rock;
    hits->semantic[i] = impl_->semantic_of_geom[root_id];
  }
}

void RayScene::Occluded16(const RayPacket16& rays, uint8_t occluded[kPacketSize], bool coherent) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // Embree 3.13's COHERENT occlusion packets over instances stall (seen on AVX-512); primary
  // rays keep the coherent hint, shadow packets always go through the incoherent path.
  (void)coherent;
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  alignas(64) RTCRay16 r;
  ToEmbree(rays, &r);
  rtcOccluded16(rays.valid, impl_->root, &context, &r);
  // Embree marks an occluded ray by setting tfar to -inf.
  for (int i = 0; i < kPacketSize; ++i) occluded[i] = rays.valid[i] != 0 && r.tfar[i] < 0.0f;
}

bool RayScene::has_rover() const { return impl_->rover != nullptr; }

void RayScene::OccludedByRover16(const RayPacket16& rays_body, uint8_t occluded[kPacketSize]) const {
  for (int i = 0; i < kPacketSize; ++i) occluded[i] = 0;
  if (!impl_->rover) return;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  alignas(64) RTCRay16 r;
  ToEmbree(rays_body, &r);
  rtcOccluded16(rays_body.valid, impl_->rover, &context, &r);
  for (int i = 0; i < kPacketSize; ++i) occluded[i] = rays_body.valid[i] != 0 && r.tfar[i] < 0.0f;
}

}  // namespace regolith::sim
