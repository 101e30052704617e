#include "slam/pipeline/pipeline.h"

#include <stdexcept>

namespace regolith::slam {
namespace {

const PipelineConfig& Checked(const PipelineConfig& config) {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument("slam config: " + why);
  return config;
}

std::vector<Eigen::Vector3f> CloudPoints(const Cloud& cloud) {
  std::vector<Eigen::Vector3f> points;
  points.reserve(cloud.size());
  for (const auto& p : cloud.points) points.emplace_back(p.x, p.y, p.z);
  return points;
}

// Empty when the frame fits the calibration, else why not (named by its time).
std::string CheckFrame(const StereoFrame& frame, const StereoCalibration& calib) {
  const std::string at = "frame t_ns=" + std::to_string(frame.t_ns) + ": ";
  for (const auto* image : {&frame.left, &frame.right}) {
    const char* side = image == &frame.left ? "left" : "right";
    if (image->empty()) return at + side + " image is empty";
    if (image->type() != CV_8UC1) return at + side + " image is not 8-bit grey (CV_8UC1)";
    if (image->cols != calib.width || image->rows != calib.height) {
      return at + side + " image is " + std::to_string(image->cols) + "x" + std::to_string(image->rows) +
             ", the calibration says " + std::to_string(calib.width) + "x" + std::to_string(calib.height);
    }
  }
  return "";
}

// Empty when a matcher's accepted result can enter the graph, else why not.
std::string CheckMatch(const MatchResult& m) {
  if (!m.T_query_match.matrix().allFinite()) return "matcher result: non-finite relative pose";
  if (!m.cov.allFinite() || !IsCovariance(m.cov) || m.cov.llt().info() != Eigen::Success) {
    return "matcher result: covariance is not symmetric positive definite";
  }
  return "";
}

}  // namespace

Pipeline::Pipeline(const PipelineConfig& config, const StereoCalibration& calib,
                   std::unique_ptr<Odometry> odometry, std::vector<std::unique_ptr<LoopMatcher>> matchers)
    : config_(Checked(config)),
      calib_(calib),
      odometry_(std::move(odometry)),
      submap_builder_(config.submap, calib),
      candidate_queue_(config.candidates),
      matchers_(std::move(matchers)),
      graph_(config.graph) {
  if (!odometry_) throw std::invalid_argument("Pipeline: no odometry given");
}

void Pipeline::ProcessImu(const ImuSample& sample) { odometry_->ProcessImu(sample); }

// Paper Fig. 2: stereo depth and odometry feed the submap builder; every finished submap
// enters the pose graph and the candidate queue, and its candidates go to the matchers.
FrameResult Pipeline::ProcessStereoFrame(const StereoFrame& frame) {
  FrameResult result;
  result.reason = CheckFrame(frame, calib_);
  if (!result.reason.empty()) return result;
  result.odometry = odometry_->ProcessFrame(frame);
  if (!result.odometry.valid) {
    result.reason = "odometry: " + result.odometry.reason;
    return result;
  }
  const DepthFrame depth = ComputeDepthFrame(frame, calib_, config_.depth);
  const SubmapFrameResult built = submap_builder_.AddFrame(depth, result.odometry);
  result.accepted = built.accepted;
  result.reason = built.reason;
  result.new_submap = built.new_submap;
  result.new_keyframe = built.new_keyframe;
  if (built.finished) {
    result.closed_submap = built.finished->id;
    CloseSubmap(built.finished);
  }
  return result;
}

void Pipeline::Finish() {
  if (auto last = submap_builder_.Finish()) CloseSubmap(last);
}

void Pipeline::CloseSubmap(const std::shared_ptr<Submap>& submap) {
  if (submap->id != static_cast<int>(submaps_.size())) {
    throw std::logic_error("Pipeline: submap " + std::to_string(submap->id) + " closed out of order, expected " +
                           std::to_string(submaps_.size()));
  }
  submaps_.push_back(submap);
  for (const auto& matcher : matchers_) matcher->OnSubmapClosed(*submap);
  AddSubmapToGraph(*submap);
  QueueCandidates(*submap);
  ProcessCandidates();
}

// The new origin is initialised from the corrected previous origin and the odometry edge, so
// that an odometry-only chain has zero residual and the graph reproduces the odometry.
void Pipeline::AddSubmapToGraph(const Submap& submap) {
  if (submap.id == 0) {
    graph_.AddNode(0, NodeKind::kSubmap, submap.T_world_submap);
    return;
  }
  const int64_t prev = submap.id - 1;
  graph_.AddNode(submap.id, NodeKind::kSubmap, graph_.Pose(prev) * submap.T_prev_this.T);
  const double floor = config_.odometry_sigma_floor;
  const Matrix6d cov = submap.T_prev_this.cov + floor * floor * Matrix6d::Identity();
  graph_.AddEdge(prev, submap.id, EdgeKind::kOdometry, submap.T_prev_this.T, cov);
}

// Covariances are asked only for the older submaps that could overlap at maximal inflation:
// marginals over the whole graph would cost O(submaps) per closed submap.
void Pipeline::QueueCandidates(const Submap& submap) {
  const std::vector<Eigen::Vector3f> points =
      submap.cloud ? CloudPoints(*submap.cloud) : std::vector<Eigen::Vector3f>{};
  const SubmapFootprint footprint =
      MakeFootprint(submap.id, SubmapPose(submap.id), points, config_.footprint_cell_m);
  const std::vector<int64_t> nearby = candidate_queue_.PossibleMatches(footprint);
  std::map<int64_t, Matrix6d> cov_new_old;
  if (!nearby.empty()) {
    const RelativeCovariances rel = graph_.ComputeRelativeCovariances(submap.id, nearby);
    if (rel.ok) {
      for (const auto& [id, pose] : rel.T_ref_node) cov_new_old[id] = pose.cov;
    } else {
      warnings_.push_back("submap " + std::to_string(submap.id) +
                          ": relative covariances failed, candidates scored without inflation: " + rel.reason);
    }
  }
  candidate_queue_.AddSubmap(footprint, cov_new_old);
}

void Pipeline::ProcessCandidates() {
  while (auto candidate = candidate_queue_.Pop()) MatchCandidate(*candidate);
}

void Pipeline::MatchCandidate(const Candidate& candidate) {
  const Submap& query = *submaps_.at(candidate.query_id);
  const Submap& match = *submaps_.at(candidate.match_id);
  ConstraintRecord record;
  record.query_id = candidate.query_id;
  record.match_id = candidate.match_id;
  record.overlap_score = candidate.score;
  if (matchers_.empty()) {
    record.modality = "none";
    record.reason = "matching: none (no matcher ran)";
    record.T_query_match = candidate.T_query_match.T;
    record.cov = candidate.T_query_match.cov;
    constraints_.push_back(record);
    return;
  }
  for (const auto& matcher : matchers_) {
    // The prior from the current graph: an earlier loop in this batch may have moved the pair.
    // The queued covariance is kept (the larger, conservative one).
    const UncertainPose prior{SubmapPose(query.id).inverse() * SubmapPose(match.id), candidate.T_query_match.cov};
    MatchResult m = matcher->Match(query, match, prior);
    if (m.accepted) {
      const std::string invalid = CheckMatch(m);
      if (!invalid.empty()) {
        m.accepted = false;
        m.reason = invalid;
      }
    }
    ConstraintRecord r = record;
    r.modality = m.modality.empty() ? matcher->Modality() : m.modality;
    r.accepted = m.accepted;
    r.reason = m.reason;
    r.T_query_match = m.T_query_match;
    r.cov = m.cov;
    if (m.accepted) {
      // Under `both`, each modality that accepts adds its own edge: two independent measurements.
      r.edge_id = graph_.AddEdge(query.id, match.id, EdgeKind::kLoopSubmap, m.T_query_match, m.cov);
      const OptimizeSummary summary = graph_.Optimize();
      if (!summary.converged) {
        warnings_.push_back("loop " + std::to_string(query.id) + "-" + std::to_string(match.id) +
                            ": pose graph did not converge: " + summary.reason);
      }
      for (const auto& s : submaps_) candidate_queue_.UpdatePose(s->id, graph_.Pose(s->id));
    }
    constraints_.push_back(r);
  }
}

Eigen::Isometry3d Pipeline::SubmapPose(int id) const { return graph_.Pose(id); }

std::vector<TimedPose> Pipeline::Trajectory() const {
  std::vector<TimedPose> poses;
  auto append = [&poses](const Submap& s, const Eigen::Isometry3d& T_world_submap) {
    for (const auto& f : s.frames) poses.push_back({f.t_ns, s.id, T_world_submap * f.T_submap_body});
  };
  for (const auto& s : submaps_) append(*s, SubmapPose(s->id));
  if (const Submap* open = submap_builder_.current()) {
    // Not closed yet: hang it off the corrected previous origin by its odometry edge.
    const Eigen::Isometry3d T_world_open =
        open->id == 0 ? open->T_world_submap : SubmapPose(open->id - 1) * open->T_prev_this.T;
    append(*open, T_world_open);
  }
  return poses;
}

}  // namespace regolith::slam
