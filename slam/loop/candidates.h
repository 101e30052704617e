#pragma once
// Candidate submap pairs for loop closing (DESIGN.md §4 loop/candidates).
//
// Every finished submap is compared with every older submap that is not its neighbour in time:
// the overlap score is the fraction of occupied cells of one submap that lie within a match
// radius of the other's cells, both brought into the newer submap's frame by the current
// estimates. The radius grows with the relative pose uncertainty from the pose graph, so that
// a drifted revisit is still proposed: r = r₀ + min(k·σ, r_max). σ bounds the 1σ displacement
// of every cell p within the older submap's radius R under a right perturbation [φ; ρ] of
// T_new_old, δ = R_new_old·(ρ − [p]×φ), along any direction u:
//     sd(uᵀδ) ≤ sd(aᵀρ) + sd(bᵀφ) ≤ √λmax(Σ_ρρ) + R·√λmax(Σ_φφ) = σ   (a = Rᵀu, |b| ≤ |p| ≤ R),
// whatever the rotation–translation cross-covariance (which odometry makes strong: yaw with
// lateral position; σ² = λρ + R²·λφ would under-estimate it by up to √2). Hence, per cell,
//     P(|uᵀδ| ≤ k·σ) ≥ P(|N(0,1)| ≤ k) (95.4 % at k = 2),  P(|δ| ≤ k·σ) ≥ P(χ²₃ ≤ k²) (73.9 %).
// R is the older (match) submap's radius for both overlap directions: the query cells that can
// overlap lie within the match's extent. A non-finite covariance inflates by r_max. Pairs
// scoring above a threshold enter a priority queue, best first. Every submap's hash grid is
// built once in its own frame (one per bucket size needed, r₀·2^l) and reused for every pair.
// Inputs are plain Eigen types (no PCL), so any cloud type can feed it.
//
// Per finished submap s (covariances of T_s_i are what PoseGraph::ComputeRelativeCovariances
// returns with ref = s):
//   ids = queue.PossibleMatches(fp_s);  rel = graph.ComputeRelativeCovariances(s, ids);
//   queue.AddSubmap(fp_s, {i → rel.T_ref_node[i].cov});  while (auto c = queue.Pop()) match(*c);
#include "slam/common/config_fields.h"
#include "slam/common/se3.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <vector>

namespace regolith::slam {

/// A compact occupancy representation of one submap's cloud.
struct SubmapFootprint {
  int64_t id = 0;                                                   ///< submap index, increasing in time
  Eigen::Isometry3d T_world_submap = Eigen::Isometry3d::Identity();  ///< current estimate
  std::vector<Eigen::Vector3f> cells_submap;  ///< occupied voxel centres, submap frame [m]
  double radius_m = 0.0;                      ///< max ‖cell‖ from the submap origin [m]
};

/// Voxelizes points given in the submap frame (one cell centre per occupied voxel, sorted).
SubmapFootprint MakeFootprint(int64_t id, const Eigen::Isometry3d& T_world_submap,
                              const std::vector<Eigen::Vector3f>& points_submap, double cell_size_m);

struct CandidateConfig {
  int min_separation = 2;        ///< skip pairs with |id_i − id_j| < this (neighbours in time) [submaps]
  double match_radius_m = 0.3;   ///< r₀: a cell overlaps when another's cell is this close [m]
  double sigma_scale = 2.0;      ///< k: the radius grows by k·σ of the relative pose [-]
  double max_inflation_m = 3.0;  ///< r_max: cap on the uncertainty inflation [m]
  double min_score = 0.3;        ///< overlap fraction needed to queue a pair [-]
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Num("min_separation", min_separation, "submaps", Bound::Closed(1, 1000000), "skip pairs with |id_i − id_j| < this (neighbours in time)");
    v.Num("match_radius_m", match_radius_m, "m", Bound::Positive(), "r₀: a cell overlaps when another's cell is this close");
    v.Num("sigma_scale", sigma_scale, "-", Bound::NonNegative(), "k: the radius grows by k·σ of the relative pose");
    v.Num("max_inflation_m", max_inflation_m, "m", Bound::NonNegative(), "r_max: cap on the uncertainty inflation");
    v.Num("min_score", min_score, "-", Bound::Closed(0, 1), "overlap fraction needed to queue a pair");
  }
  bool IsValid(std::string* why) const { return config::Validate(*this, why); }
};

struct Candidate {
  int64_t query_id = 0;     ///< the newer submap
  int64_t match_id = 0;     ///< the older submap
  double score = 0.0;       ///< overlap fraction in [0, 1]
  double radius_m = 0.0;    ///< match radius used, r₀ + inflation [m]
  UncertainPose T_query_match;  ///< prior relative pose from the estimates, covariance from the graph
};

/// σ of the cell displacement bound above, (√λmax(Σ_ρρ) + R·√λmax(Σ_φφ)) [m]; NaN if Σ is not finite.
double CellDisplacementSigma(const Matrix6d& cov_new_old, double radius_m);

/// Fraction of `a`'s cells within radius_m of a cell of `b`, `b` given in a's frame via T_a_b.
double OverlapFraction(const std::vector<Eigen::Vector3f>& cells_a,
                       const std::vector<Eigen::Vector3f>& cells_b, const Eigen::Isometry3d& T_a_b,
                       double radius_m);

class CandidateQueue {
 public:
  explicit CandidateQueue(const CandidateConfig& config = {});

  /// Older non-adjacent submaps that could overlap `submap` even at the maximum inflation
  /// (bounding spheres within r₀ + r_max): the ids to ask the graph covariances for, so that
  /// the marginals are computed for a few nearby submaps rather than the whole map.
  std::vector<int64_t> PossibleMatches(const SubmapFootprint& submap) const;
  /// Scores a finished submap against all older non-adjacent ones and queues those above the
  /// threshold. cov_new_old[id] is the covariance of T_new_old from the graph (missing id: no
  /// inflation). Returns every scored pair (queued or not), in ascending id of the older submap.
  std::vector<Candidate> AddSubmap(const SubmapFootprint& submap,
                                   const std::map<int64_t, Matrix6d>& cov_new_old);
  /// Updates an estimate after the graph was re-optimized (affects later scoring only).
  void UpdatePose(int64_t id, const Eigen::Isometry3d& T_world_submap);
  /// The best queued pair, removed from the queue; nullopt when empty.
  std::optional<Candidate> Pop();
  size_t size() const { return queue_.size(); }
  bool empty() const { return queue_.empty(); }
  const CandidateConfig& config() const { return config_; }

 private:
  struct WorseFirst {
    bool operator()(const Candidate& a, const Candidate& b) const;
  };
  struct Entry;  // a footprint and its grids
  Candidate Score(Entry& query, Entry& match, const Matrix6d& cov) const;  ///< fills the grids' cache
  bool Eligible(const SubmapFootprint& query, int64_t old_id) const;
  static bool SpheresWithin(const SubmapFootprint& a, const SubmapFootprint& b, double radius_m);

  CandidateConfig config_;
  std::map<int64_t, std::shared_ptr<Entry>> submaps_;
  std::priority_queue<Candidate, std::vector<Candidate>, WorseFirst> queue_;
};

}  // namespace regolith::slam
