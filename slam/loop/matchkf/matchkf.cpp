#include "slam/loop/matchkf/matchkf.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "slam/common/append_format.h"

namespace regolith::slam {
namespace {

// The steps in §IV-B order: a rejection from a later step says more about the candidate.
int StepOf(const std::string& reason) {
  static const std::vector<std::string> order{"no_keyframes",    "bow_window",      "bow_global_threshold",
                                              "too_few_matches", "pnp_inliers",     "depth_coherence",
                                              "refinement_not_converged", "roll_pitch",      "uncertain"};
  return static_cast<int>(std::find(order.begin(), order.end(), reason) - order.begin());
}

MatchResult Rejected(const std::string& reason, const std::string& details = "") {
  MatchResult r;
  r.modality = "kf";
  r.reason = reason;
  r.details = details;
  return r;
}

constexpr double kDegPerRad = 180.0 / M_PI;

}  // namespace

bool MatchKfConfig::IsValid(std::string* why) const {
  if (!config::Validate(*this, why)) return false;
  if (window_keyframes % 2 == 0) {
    if (why) *why = "window_keyframes: " + std::to_string(window_keyframes) + " must be odd (centred on the best)";
    return false;
  }
  return true;
}

Eigen::Vector2d RollPitch(const Eigen::Matrix3d& R) {
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return {roll, pitch};
}

KfMatcher::KfMatcher(const MatchKfConfig& config, std::shared_ptr<KeyframeBowCache> cache)
    : config_(config), cache_(std::move(cache)), global_(config.global_ratio) {
  std::string why;
  if (!config_.IsValid(&why)) throw std::invalid_argument("matchkf." + why);
  if (!cache_) throw std::invalid_argument("KfMatcher: no keyframe BoW cache");
}

// Steps 1–2: for every keyframe of the newer submap, its best keyframe of the older one, kept
// through the window and global checks; survivors best score first.
std::vector<KfMatcher::PairScore> KfMatcher::SelectPairs(const Submap& query, const Submap& match,
                                                         std::string* reason) {
  std::vector<std::shared_ptr<const KeyframeBow>> older;
  for (const Keyframe& kf : match.keyframes) older.push_back(cache_->Get(kf.id));
  std::vector<PairScore> kept;
  *reason = "bow_window";
  for (size_t i = 0; i < query.keyframes.size(); ++i) {
    const auto words = cache_->Get(query.keyframes[i].id);
    std::vector<double> scores;
    for (const auto& o : older) scores.push_back(bow::L1Score(words->bow, o->bow));
    const WindowSelection window = SelectByWindow(scores, config_.window_keyframes, config_.window_ratio);
    if (window.best < 0) continue;
    const bool above_global = global_.Evaluate(window.score);  // every evaluation counts
    if (!window.accepted) continue;
    if (!above_global) {
      *reason = "bow_global_threshold";
      continue;
    }
    kept.push_back({static_cast<int>(i), window.best, window.score});
  }
  std::stable_sort(kept.begin(), kept.end(), [](const PairScore& a, const PairScore& b) { return a.score > b.score; });
  if (kept.size() > static_cast<size_t>(config_.max_verified_pairs)) kept.resize(static_cast<size_t>(config_.max_verified_pairs));
  return kept;
}

// Steps 3–7 for one keyframe pair.
MatchResult KfMatcher::VerifyPair(const Submap& query, const Submap& match, const PairScore& pair) const {
  const Keyframe& k1 = query.keyframes[static_cast<size_t>(pair.k1)];
  const Keyframe& k0 = match.keyframes[static_cast<size_t>(pair.k0)];
  const std::vector<Correspondence> pairs = MatchKeyframeFeatures(
      k0, *cache_->Get(k0.id), k1, *cache_->Get(k1.id), config_.max_hamming, config_.nn_ratio);
  const double fb = k0.K(0, 0) * k0.baseline_m;  // σ_z = z²·σ_d/(f·b) of k0's stereo
  const double depth_noise_per_m = fb > 0.0 ? config_.disparity_sigma_px / fb : 0.0;
  const KeyframePoseResult pose = EstimateKeyframePose(pairs, k1.K, config_, depth_noise_per_m);
  std::string details;
  AppendFormat(&details, " pair=%d/%d score=%.4f matches=%d inliers=%d coherent=%d", k1.id, k0.id, pair.score,
               pose.matches, pose.inliers, pose.coherent);
  if (!pose.accepted) return Rejected(pose.reason, details);
  // Step 7: T_s1_s0 = T_s1_k1 · T_k1_k0 · T_s0_k0⁻¹, covariance to first order.
  const UncertainPose s1_k1{k1.T_submap_kf, k1.cov_submap_kf};
  const UncertainPose k1_k0{pose.T_k1_k0, pose.cov};
  const UncertainPose s0_k0{k0.T_submap_kf, k0.cov_submap_kf};
  const UncertainPose s1_s0 = Compose(Compose(s1_k1, k1_k0), Inverse(s0_k0));
  const Eigen::Vector2d roll_pitch = RollPitch(s1_s0.T.linear());
  AppendFormat(&details, " roll_deg=%.2f pitch_deg=%.2f", roll_pitch.x() * kDegPerRad, roll_pitch.y() * kDegPerRad);
  if (std::abs(roll_pitch.x()) > config_.max_roll_pitch_rad || std::abs(roll_pitch.y()) > config_.max_roll_pitch_rad)
    return Rejected("roll_pitch", details);
  // Step 8's gate: a constraint whose own 1σ is beyond the evaluation's correctness tolerance
  // (the defaults) cannot be told right from wrong by its own evidence.
  const double sigma_rotation = WorstSigma(s1_s0.cov.topLeftCorner<3, 3>());
  const double sigma_position = WorstSigma(s1_s0.cov.bottomRightCorner<3, 3>());
  AppendFormat(&details, " sigma_rot_deg=%.2f sigma_pos_m=%.3f", sigma_rotation * kDegPerRad, sigma_position);
  if (!(sigma_rotation <= config_.max_sigma_rotation_rad) || !(sigma_position <= config_.max_sigma_position_m))
    return Rejected("uncertain", details);
  MatchResult r;
  r.details = details;
  r.accepted = true;
  r.modality = "kf";
  r.T_query_match = s1_s0.T;
  r.cov = s1_s0.cov;
  r.score = static_cast<double>(pose.coherent) / pose.matches;
  r.evidence.query_keyframe_id = k1.id;
  r.evidence.match_keyframe_id = k0.id;
  for (int i : pose.coherent_pairs) r.evidence.features.emplace_back(pairs[i].feature_k1, pairs[i].feature_k0);
  return r;
}

MatchResult KfMatcher::Match(const Submap& query, const Submap& match, const UncertainPose& prior) {
  (void)prior;
  std::string summary;
  AppendFormat(&summary, "keyframes=%zu/%zu", query.keyframes.size(), match.keyframes.size());
  if (query.keyframes.empty() || match.keyframes.empty()) return Rejected("no_keyframes", summary);
  std::string reason;
  const std::vector<PairScore> pairs = SelectPairs(query, match, &reason);
  AppendFormat(&summary, " selected=%zu", pairs.size());
  MatchResult furthest = Rejected(reason);
  int verified = 0;
  for (const PairScore& pair : pairs) {
    MatchResult r = VerifyPair(query, match, pair);
    ++verified;
    if (r.accepted || StepOf(r.reason) > StepOf(furthest.reason)) furthest = r;
    if (r.accepted) break;
  }
  AppendFormat(&summary, " verified=%d", verified);
  furthest.details = summary + furthest.details;  // the pair that went furthest (or was accepted)
  return furthest;
}

std::unique_ptr<LoopMatcher> MakeKfMatcher(const MatchKfConfig& config, std::shared_ptr<KeyframeBowCache> cache) {
  if (!cache) cache = std::make_shared<KeyframeBowCache>();
  cache->Configure(config.vocabulary_file, config.direct_index_level);
  return std::make_unique<KfMatcher>(config, std::move(cache));
}

}  // namespace regolith::slam
