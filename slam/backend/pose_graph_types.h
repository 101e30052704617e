#pragma once
// Value types of the pose graph: node/edge kinds, the solver config and per-call results.
// Covariances are of right perturbations in tangent order [rotation, translation]
// (slam/common/se3.h).
#include "slam/common/config_fields.h"
#include "slam/common/se3.h"

#include <cstdint>
#include <map>
#include <string>

namespace regolith::slam {

enum class NodeKind { kSubmap, kKeyframe };
enum class EdgeKind { kOdometry, kKeyframeInSubmap, kLoopKeyframe, kLoopSubmap };
const char* ToString(NodeKind kind);
const char* ToString(EdgeKind kind);
bool IsLoop(EdgeKind kind);

struct PoseGraphConfig {
  /// Cauchy scale c on the whitened loop residual [σ]: ρ(s) = c²·log(1 + s/c²), s = ‖r‖².
  /// Trade-off (IRLS on one loop against a chain): a correct loop with innovation d σ closes
  /// from the odometry warm start without a local-minimum barrier while c² ≳ 0.2·d², and a wrong
  /// loop at D σ drags the graph by ≈ c²/D² of its claimed offset. c = 1 left correct loops
  /// with 3–5σ innovation half-closed on the synthetic square; c = 2 closed all 30 seeds.
  double cauchy_scale = 2.0;
  int max_iterations = 50;           ///< Levenberg–Marquardt iterations per Optimize() [-]
  double function_tolerance = 1e-6;  ///< stop when the relative cost change is below this [-]
  /// Levenberg–Marquardt initial trust-region radius [-]. Large: near Gauss–Newton steps from
  /// the warm start (the first loop closure at 1000 submaps took 11 instead of 18 iterations
  /// than with Ceres' default 1e4); LM still rejects steps that raise the cost.
  double initial_trust_region_radius = 1e8;
  int num_threads = 1;               ///< Ceres threads [-]
  /// Relative covariances across loops: at most this many loop edges (those nearest along the
  /// chain to the queried submaps) enter the local marginal; the others are dropped, which can
  /// only enlarge the covariance (pose_graph_local_covariance.cpp) [edges].
  int covariance_max_loops = 8;
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Num("cauchy_scale", cauchy_scale, "σ", Bound::Positive(), "Cauchy scale c on the whitened loop residual");
    v.Num("max_iterations", max_iterations, "-", Bound::Closed(1, 100000), "Levenberg–Marquardt iterations per Optimize()");
    v.Num("function_tolerance", function_tolerance, "-", Bound::Positive(), "stop when the relative cost change is below this");
    v.Num("num_threads", num_threads, "-", Bound::Closed(1, 256), "Ceres threads");
    v.Num("initial_trust_region_radius", initial_trust_region_radius, "-", Bound::Positive(), "Levenberg–Marquardt initial trust-region radius");
    v.Num("covariance_max_loops", covariance_max_loops, "edges", Bound::Closed(0, 1000),
          "loop edges nearest to the queried submaps in the local marginal of relative covariances");
  }
  bool IsValid(std::string* why) const { return config::Validate(*this, why); }
};

struct OptimizeSummary {
  bool converged = false;   ///< Ceres reported a usable solution
  std::string reason;       ///< Ceres' termination message
  int iterations = 0;       ///< LM iterations [-]
  double initial_cost = 0;  ///< ½Σρ(‖r‖²) before [-]
  double final_cost = 0;    ///< ½Σρ(‖r‖²) after [-]
};

struct EdgeInfo {
  int id = -1;
  int64_t from = 0, to = 0;
  EdgeKind kind = EdgeKind::kOdometry;
  Eigen::Isometry3d T_from_to = Eigen::Isometry3d::Identity();  ///< the measurement
  Matrix6d cov = Matrix6d::Identity();                          ///< [rad², rad·m, m²]
  bool enabled = true;
};

struct EdgeResidual {
  int edge_id = -1;
  Vector6d error = Vector6d::Zero();  ///< [2·vec(δq); δp] of T_meas⁻¹·T_est [rad, m]
  double chi2 = 0.0;                  ///< squared Mahalanobis distance eᵀΣ⁻¹e [-]
  double robust_weight = 1.0;         ///< ρ'(chi2): 1 for quadratic edges, < 1 when down-weighted [-]
};

/// Covariance of T_ref_node for each requested node (marginals of the graph, first order).
struct RelativeCovariances {
  bool ok = false;
  std::string reason;                              ///< why they could not be computed
  /// How: "chain" (exact chain composition for all), "local" (some through the local
  /// marginal), or "ceres" (the full marginal of the graph).
  std::string method;
  std::map<int64_t, UncertainPose> T_ref_node;     ///< node id → T_ref_node with its covariance
};

}  // namespace regolith::slam
