#include "slam/loop/candidates.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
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

// Spatial hash with bucket size ≥ radius: any point within the radius of a query lies in one
// of the 27 buckets around the query's bucket.
class RadiusGrid {
 public:
  RadiusGrid(const std::vector<Eigen::Vector3f>& points, double bucket) : bucket_(bucket) {
    for (const auto& p : points) {
      const Eigen::Vector3i i = Index(p, bucket_);
      buckets_[Key(i.x(), i.y(), i.z())].push_back(p);
    }
  }
  double bucket() const { return bucket_; }
  bool HasNeighbour(const Eigen::Vector3f& q, double radius) const {
    const Eigen::Vector3i c = Index(q, bucket_);
    const float r2 = static_cast<float>(radius * radius);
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
  double bucket_;
  std::unordered_map<int64_t, std::vector<Eigen::Vector3f>> buckets_;
};

/// Fraction of `cells_a` (a's frame) within radius of a cell in `grid_b` (b's frame).
double Fraction(const std::vector<Eigen::Vector3f>& cells_a, const RadiusGrid& grid_b,
                const Eigen::Isometry3d& T_b_a, double radius) {
  if (cells_a.empty()) return 0.0;
  const Eigen::Isometry3f T = T_b_a.cast<float>();
  size_t hits = 0;
  for (const auto& p : cells_a) hits += grid_b.HasNeighbour(T * p, radius) ? 1 : 0;
  return static_cast<double>(hits) / cells_a.size();
}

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

double CellDisplacementSigma(const Matrix6d& cov_new_old, double radius_m) {
  if (!cov_new_old.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(std::max(0.0, MaxEigenvalue(cov_new_old.bottomRightCorner<3, 3>()))) +
         radius_m * std::sqrt(std::max(0.0, MaxEigenvalue(cov_new_old.topLeftCorner<3, 3>())));
}

double OverlapFraction(const std::vector<Eigen::Vector3f>& cells_a,
                       const std::vector<Eigen::Vector3f>& cells_b, const Eigen::Isometry3d& T_a_b,
                       double radius_m) {
  if (cells_a.empty() || cells_b.empty()) return 0.0;
  return Fraction(cells_a, RadiusGrid(cells_b, radius_m), T_a_b.inverse(), radius_m);
}

// A footprint with its hash grids in its own frame, built on first use per bucket level.
struct CandidateQueue::Entry {
  SubmapFootprint footprint;
  std::map<int, std::unique_ptr<RadiusGrid>> grids;  ///< level l: bucket r₀·2^l
  const RadiusGrid& Grid(double radius, double base) {
    const int level = std::max(0, static_cast<int>(std::ceil(std::log2(radius / base) - 1e-12)));
    auto& grid = grids[level];
    if (!grid) grid = std::make_unique<RadiusGrid>(footprint.cells_submap, base * std::ldexp(1.0, level));
    return *grid;
  }
};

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

Candidate CandidateQueue::Score(Entry& query_entry, Entry& match_entry, const Matrix6d& cov) const {
  const SubmapFootprint& query = query_entry.footprint;
  const SubmapFootprint& match = match_entry.footprint;
  Candidate c;
  c.query_id = query.id;
  c.match_id = match.id;
  c.T_query_match.T = query.T_world_submap.inverse() * match.T_world_submap;
  c.T_query_match.cov = cov;
  const double sigma = CellDisplacementSigma(cov, match.radius_m);  // the header's bound
  const double inflation = std::isfinite(sigma) ? std::min(config_.sigma_scale * sigma, config_.max_inflation_m)
                                                : config_.max_inflation_m;
  c.radius_m = config_.match_radius_m + inflation;
  if (!SpheresWithin(query, match, c.radius_m)) return c;  // cannot overlap
  // The fraction relative to either submap, whichever is larger: a short submap wholly inside a
  // long one overlaps fully even though it covers little of the long one. Each side's cells go
  // into the other's frame and are looked up in the other's own grid.
  const double base = config_.match_radius_m;
  const double q_in_m =
      Fraction(query.cells_submap, match_entry.Grid(c.radius_m, base), c.T_query_match.T.inverse(), c.radius_m);
  const double m_in_q = Fraction(match.cells_submap, query_entry.Grid(c.radius_m, base), c.T_query_match.T, c.radius_m);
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
    if (Eligible(submap, id) && SpheresWithin(submap, old->footprint, reach)) ids.push_back(id);
  return ids;
}

std::vector<Candidate> CandidateQueue::AddSubmap(const SubmapFootprint& submap,
                                                 const std::map<int64_t, Matrix6d>& cov_new_old) {
  if (submaps_.count(submap.id)) throw std::invalid_argument("CandidateQueue: submap " + std::to_string(submap.id) + " added twice");
  auto entry = std::make_shared<Entry>();
  entry->footprint = submap;
  std::vector<Candidate> scored;
  for (const auto& [id, old] : submaps_) {
    if (!Eligible(submap, id)) continue;
    const auto it = cov_new_old.find(id);
    const Candidate c = Score(*entry, *old, it == cov_new_old.end() ? Matrix6d::Zero() : it->second);
    if (c.score >= config_.min_score && c.score > 0.0) queue_.push(c);
    scored.push_back(c);
  }
  submaps_.emplace(submap.id, std::move(entry));
  return scored;
}

void CandidateQueue::UpdatePose(int64_t id, const Eigen::Isometry3d& T_world_submap) {
  const auto it = submaps_.find(id);
  if (it == submaps_.end()) throw std::invalid_argument("CandidateQueue: no submap " + std::to_string(id));
  it->second->footprint.T_world_submap = T_world_submap;
}

std::optional<Candidate> CandidateQueue::Pop() {
  if (queue_.empty()) return std::nullopt;
  Candidate best = queue_.top();
  queue_.pop();
  return best;
}

}  // namespace regolith::slam
