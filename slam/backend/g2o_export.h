#pragma once
// Export of the pose graph in the g2o text format that external tools read
// (g2o_viewer, the ceres pose_graph_3d example, evo, GTSAM's readG2o):
//
//   VERTEX_SE3:QUAT id x y z qx qy qz qw
//   FIX id
//   EDGE_SE3:QUAT from to x y z qx qy qz qw  I11 I12 .. I16 I22 .. I66   (upper triangle, 21 values)
//
// g2o's EdgeSE3 error is [δt; δq.vec] of Δ = T_meas⁻¹·T_from⁻¹·T_to, i.e. translation FIRST and
// the rotation as the quaternion vector part (≈ φ/2), while ours is [φ; ρ] of the same Δ
// (slam/common/se3.h). With e_ours = M·e_g2o, M = [[0, 2I], [I, 0]], the information matrix
// is converted as Ω_g2o = Mᵀ·Σ⁻¹·M. Disabled edges are not written (one comment line each).
#include "slam/backend/pose_graph.h"

#include <ostream>
#include <string>

namespace regolith::slam {

/// Ω_g2o of an edge covariance given in our [rotation, translation] right-perturbation tangent.
Matrix6d G2oInformation(const Matrix6d& cov);
/// The covariance in our tangent back from a g2o information matrix (inverse of the above).
Matrix6d CovarianceFromG2oInformation(const Matrix6d& information_g2o);

void WriteG2o(const PoseGraph& graph, std::ostream& os);
/// Writes to a file; throws std::runtime_error naming the path when it cannot be written.
void WriteG2oFile(const PoseGraph& graph, const std::string& path);

}  // namespace regolith::slam
