#pragma once
// Shared by `regolith render` and the render benches: the camera pose standing on a terrain, and
// writing one rendered stereo pair (PNG, EXR, camera.yaml) into a folder.
#include <Eigen/Geometry>

#include <string>

#include "sim/render/renderer.h"
#include "terrain/terrain.h"

namespace regolith::tools {

/// Body pose standing on the heightfield at world (x, y), level, facing yaw (counter-clockwise
/// from east, the world x axis) [rad]: the origin sim::PathConfig{}.body_height_m (0.3 m) above
/// the ground, as `regolith simulate` places it; the rig's mast lifts the cameras above that.
Eigen::Isometry3d BodyOnGround(const terrain::Terrain& terrain, double x, double y, double yaw_rad);

/// Creates the folder and proves it is writable (throws naming the folder otherwise).
void PrepareWritableFolder(const std::string& dir);

/// Writes left.png, right.png, depth.exr, semantic.png, camera.yaml. Throws naming the file.
void WriteStereoPair(const std::string& dir, const sim::StereoPair& pair, const sim::StereoRigConfig& rig);

}  // namespace regolith::tools
