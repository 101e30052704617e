#pragma once
// Where the 16 rays of a primary packet sit inside an 8x8 pixel tile. Shared by the renderer
// (render_view.cpp) and the bare-Embree baseline (ray_scene_bare.cpp) so both trace the same
// packets. Internal to sim/render.
namespace regolith::sim::packet_layout {

constexpr int kTileSide = 8;                           ///< pixels per tile side
constexpr int kCols = 4;                               ///< packet width [px] (4x4 or 8x2)
constexpr int kRows = 16 / kCols;                      ///< packet height [px]
constexpr int kPacketsPerTile = kTileSide * kTileSide / 16;

/// Pixel (u, v) of lane i of packet `part` of tile (tx, ty).
inline void Pixel(int tx, int ty, int part, int i, int* u, int* v) {
  constexpr int per_row = kTileSide / kCols;
  *u = tx * kTileSide + (part % per_row) * kCols + i % kCols;
  *v = ty * kTileSide + (part / per_row) * kRows + i / kCols;
}

}  // namespace regolith::sim::packet_layout
