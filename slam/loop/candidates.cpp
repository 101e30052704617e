#include "slam/loop/candidates.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace regolith::slam {
namespace {

// Packs a voxel index into one key (21 bits per axis: ±10⁶ cells).
int64_t Key(int64_t x, int64_t y, int64_t z) {
  constexpr int64_t kOffset = 1 << 20, kMask = (1 << 21) - 1;
  return ((x + kOffset) & kMask) << 42 | ((y + kOffset) & kMask) << 21 | ((z + kOffset) & kMask);
}

Eigen::Vector3i Index(const Eigen::Vector3f& p, double cell) {
  return (p.cast<double>() / cell).array().floor().cast<int>();
}

// Spatial hash with bucket size = radius: any point within the radius of a query lies in one
// of the 27 buckets around the query's bucket.
class RadiusGrid {
 public:
  RadiusGrid(const std::vector<Eigen::Vector3f>& points, double radius) : radius_(radius) {
    for (const auto& p : points) {
      const Eigen::Vector3i i = Index(p, radius_);
      buckets_[Key(i.x(), i.y(), i.z())].push_back(p);
    }
  }
  bool HasNeighbour(const Eigen::Vector3f& q) const {
    const Eigen::Vector3i c = Index(q, radius_);
    const float r2 = static_cast<float>(radius_ * radius_);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = buckets_.find(Key(c.x() + dx, c.y() + dy, c.z() + dz));
          if (it == buckets_.end()) continue;
          for (const auto& p : it->second)
            if ((p - q).squaredNorm() <= r2) return true;
        }
    return false;
  }

 private:
  double radius_;
  std::unordered_map<int64_t, std::vector<Eigen::Vector3f>> buckets_;
};

double MaxEigenvalue(const Matrix3d& m) {
  return Eigen::SelfAdjointEigenSolver<Matrix3d>(0.5 * (m + m.transpose())).eigenvalues().maxCoeff();
}

}  // namespace

SubmapFootprint MakeFootprint(int64_t id, const Eigen::Isometry3d& T_world_submap,
                              const std::vector<Eigen::Vector3f>& points_submap, double cell_size_m) {
  if (!(cell_size_m > 0.0)) {
    std::ostringstream msg;
    msg << "MakeFootprint: cell_size_m must be > 0, got " << cell_size_m;
    throw std::invalid_argument(msg.str());
  }
  std::map<int64_t, Eigen::Vector3i> cells;  // ordered: deterministic output
  for (const auto& p : points_submap) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3i i = Index(p, cell_size_m);
    cells.emplace(Key(i.x(), i.y(), i.z()), i);
  }
  SubmapFootprint out;
  out.id = id;
  out.T_world_submap = T_world_submap;
  out.cells_submap.reserve(cells.size());
  for (const auto& [key, i] : cells) {
    const Eigen::Vector3f c = ((i.cast<double>().array() + 0.5) * cell_size_m).matrix().cast<float>();
    out.cells_submap.push_back(c);
    out.radius_m = std::max(out.radius_m, static_cast<double>(c.norm()));
  }
  return out;
}

bool CandidateConfig::IsValid(std::string* why) const {
  std::ostringstream msg;
  if (min_separation < 1) msg << "candidates.min_separation must be ≥ 1, got " << min_separation;
  else if (!(match_radius_m > 0.0)) msg << "candidates.match_radius_m must be > 0, got " << match_radius_m;
  else if (!(sigma_scale >= 0.0)) msg << "candidates.sigma_scale must be ≥ 0, got " << sigma_scale;
  else if (!(max_inflation_m >= 0.0)) msg << "candidates.max_inflation_m must be ≥ 0, got " << max_inflation_m;
  else if (!(min_score >= 0.0 && min_score <= 1.0)) msg << "candidates.min_score must be in [0, 1], got " << min_score;
  else return true;
  if (why) *why = msg.str();
  return false;
}

double OverlapFraction(const std::vector<Eigen::Vector3f>& cells_a,
                       const std::vector<Eigen::Vector3f>& cells_b, const Eigen::Isometry3d& T_a_b,
                       double radius_m) {
  if (cells_a.empty() || cells_b.empty()) return 0.0;
  const Eigen::Isometry3f T = T_a_b.cast<float>();
  std::vector<Eigen::Vector3f> b_in_a;
  b_in_a.reserve(cells_b.size());
  for (const auto& p : cells_b) b_in_a.push_back(T * p);
  const RadiusGrid grid(b_in_a, radius_m);
  size_t hits = 0;
  for (const auto& p : cells_a) hits += grid.HasNeighbour(p) ? 1 : 0;
  return static_cast<double>(hits) / cells_a.size();
}

CandidateQueue::CandidateQueue(const CandidateConfig& config) : config_(config) {
  std::string why;
  if (!config_.IsValid(&why)) throw std::invalid_argument("CandidateQueue: " + why);
}

bool CandidateQueue::WorseFirst::operator()(const Candidate& a, const Candidate& b) const {
  // priority_queue pops the "largest": highest score, then newest query, then oldest match.
  if (a.score != b.score) return a.score < b.score;
  if (a.query_id != b.query_id) return a.query_id < b.query_id;
  return a.match_id > b.match_id;
}

Candidate CandidateQueue::Score(const SubmapFootprint& query, const SubmapFootprint& match,
                                const Matrix6d& cov) const {
  Candidate c;
  c.query_id = query.id;
  c.match_id = match.id;
  c.T_query_match.T = query.T_world_submap.inverse() * match.T_world_submap;
  c.T_query_match.cov = cov;
  const double sigma2 = std::max(0.0, MaxEigenvalue(cov.bottomRightCorner<3, 3>())) +
                        std::max(0.0, MaxEigenvalue(cov.topLeftCorner<3, 3>())) * match.radius_m * match.radius_m;
  c.radius_m = config_.match_radius_m + std::min(config_.sigma_scale * std::sqrt(sigma2), config_.max_inflation_m);
  if (!SpheresWithin(query, match, c.radius_m)) return c;  // cannot overlap
  // The fraction relative to either submap, whichever is larger: a short submap wholly inside a
  // long one overlaps fully even though it covers little of the long one.
  const double q_in_m = OverlapFraction(query.cells_submap, match.cells_submap, c.T_query_match.T, c.radius_m);
  const double m_in_q = OverlapFraction(match.cells_submap, query.cells_submap, c.T_query_match.T.inverse(), c.radius_m);
  c.score = std::max(q_in_m, m_in_q);
  return c;
}

bool CandidateQueue::SpheresWithin(const SubmapFootprint& a, const SubmapFootprint& b, double radius_m) {
  const double d = (a.T_world_submap.translation() - b.T_world_submap.translation()).norm();
  return d <= a.radius_m + b.radius_m + radius_m;
}

bool CandidateQueue::Eligible(const SubmapFootprint& query, int64_t old_id) const {
  return old_id < query.id && query.id - old_id >= config_.min_separation;  // older, non-adjacent
}

std::vector<int64_t> CandidateQueue::PossibleMatches(const SubmapFootprint& submap) const {
  std::vector<int64_t> ids;
  const double reach = config_.match_radius_m + config_.max_inflation_m;
  for (const auto& [id, old] : submaps_)
    if (Eligible(submap, id) && SpheresWithin(submap, old, reach)) ids.push_back(id);
  return ids;
}

std::vector<Candidate> CandidateQueue::AddSubmap(const SubmapFootprint& submap,
                                                 const std::map<int64_t, Matrix6d>& cov_new_old) {
  if (submaps_.count(submap.id)) throw std::invalid_argument("CandidateQueue: submap " + std::to_string(submap.id) + " added twice");
  std::vector<Candidate> scored;
  for (const auto& [id, old] : submaps_) {
    if (!Eligible(submap, id)) continue;
    const auto it = cov_new_old.find(id);
    const Candidate c = Score(submap, old, it == cov_new_old.end() ? Matrix6d::Zero() : it->second);
    if (c.score >= config_.min_score && c.score > 0.0) queue_.push(c);
    scored.push_back(c);
  }
  submaps_.emplace(submap.id, submap);
  return scored;
}

void CandidateQueue::UpdatePose(int64_t id, const Eigen::Isometry3d& T_world_submap) {
  const auto it = submaps_.find(id);
  if (it == submaps_.end()) throw std::invalid_argument("CandidateQueue: no submap " + std::to_string(id));
  it->second.T_world_submap = T_world_submap;
}

std::optional<Candidate> CandidateQueue::Pop() {
  if (queue_.empty()) return std::nullopt;
  Candidate best = queue_.top();
  queue_.pop();
  return best;
}

}  // namespace regolith::slam
