#include "slam/backend/g2o_export.h"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace regolith::slam {
namespace {

// e_ours = M·e_g2o with e_ours = [φ; ρ], e_g2o = [ρ; q.vec], φ ≈ 2·q.vec.
Matrix6d OursFromG2o() {
  Matrix6d M = Matrix6d::Zero();
  M.block<3, 3>(0, 3) = 2.0 * Matrix3d::Identity();
  M.block<3, 3>(3, 0) = Matrix3d::Identity();
  return M;
}

void WritePose(std::ostream& os, const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(T.linear()).normalized();
  const Vector3d t = T.translation();
  os << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z()
     << ' ' << q.w();
}

}  // namespace

Matrix6d G2oInformation(const Matrix6d& cov) {
  const Matrix6d M = OursFromG2o();
  const Matrix6d info = M.transpose() * cov.inverse() * M;
  return 0.5 * (info + info.transpose());
}

Matrix6d CovarianceFromG2oInformation(const Matrix6d& information_g2o) {
  const Matrix6d M = OursFromG2o();
  const Matrix6d cov = M * information_g2o.inverse() * M.transpose();
  return 0.5 * (cov + cov.transpose());
}

void WriteG2o(const PoseGraph& graph, std::ostream& os) {
  os << std::setprecision(12);
  for (int64_t id : graph.NodeIds()) {
    os << "VERTEX_SE3:QUAT " << id << ' ';
    WritePose(os, graph.Pose(id));
    os << '\n';
  }
  if (!graph.NodeIds().empty()) os << "FIX " << graph.FixedNode() << '\n';
  for (const EdgeInfo& edge : graph.Edges()) {
    if (!edge.enabled) {
      os << "# disabled " << ToString(edge.kind) << " edge " << edge.from << ' ' << edge.to << '\n';
      continue;
    }
    os << "EDGE_SE3:QUAT " << edge.from << ' ' << edge.to << ' ';
    WritePose(os, edge.T_from_to);
    const Matrix6d info = G2oInformation(edge.cov);
    for (int r = 0; r < 6; ++r)
      for (int c = r; c < 6; ++c) os << ' ' << info(r, c);
    os << '\n';
  }
}

void WriteG2oFile(const PoseGraph& graph, const std::string& path) {
  std::ofstream file(path);
  if (!file) throw std::runtime_error("cannot write g2o file '" + path + "'");
  WriteG2o(graph, file);
  if (!file) throw std::runtime_error("error while writing g2o file '" + path + "'");
}

}  // namespace regolith::slam
