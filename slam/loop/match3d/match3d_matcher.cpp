#include "slam/loop/match3d/match3d_matcher.h"

#include <stdexcept>

#include "slam/common/append_format.h"
#include "slam/loop/match3d/correspondences.h"
#include "slam/loop/match3d/guided_correspondences.h"
#include "slam/loop/match3d/hypotheses.h"

namespace regolith::slam {
namespace {

const Match3dConfig& Checked(const Match3dConfig& config) {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument("match3d: " + why);
  return config;
}

Match3dResult Rejected(Match3dResult r, const char* reason) {
  r.result.accepted = false;
  r.result.reason = reason;
  return r;
}

}  // namespace

std::string Match3dDetails(const Match3dResult& r) {
  std::string text;
  AppendFormat(&text, "keypoints=%d/%d correspondences=%d hypotheses=%d consistent=%d", r.query_keypoints,
               r.match_keypoints, r.correspondences, r.hypotheses, r.consistent);
  if (r.consistent > 0)
    AppendFormat(&text, " votes=%d mahalanobis2=%.2f icp_iterations=%d fitness_m=%.4f overlap=%.3f", r.votes,
                 r.mahalanobis2, r.icp.iterations, r.icp.fitness_m, r.icp.overlap);
  if (r.icp_mahalanobis2 > 0.0) AppendFormat(&text, " icp_mahalanobis2=%.2f", r.icp_mahalanobis2);
  return text;
}

Match3dMatcher::Match3dMatcher(const Match3dConfig& config, std::shared_ptr<Match3dFeatureCache> cache)
    : config_(Checked(config)), cache_(cache ? std::move(cache) : std::make_shared<Match3dFeatureCache>()) {}

void Match3dMatcher::OnSubmapClosed(const Submap& submap) { cache_->Get(submap, config_); }

MatchResult Match3dMatcher::Match(const Submap& query, const Submap& match, const UncertainPose& prior) {
  // Get() returns the cached features; it computes them only if OnSubmapClosed was skipped.
  const SubmapFeaturesPtr q = cache_->Get(query, config_);
  const SubmapFeaturesPtr m = cache_->Get(match, config_);
  Match3dResult r = MatchFeatures(*q, *m, prior);
  r.result.details = Match3dDetails(r);
  return r.result;
}

// Paper §IV-A: correspondences -> Hough3D -> prior gate -> most voted -> ICP -> checks.
Match3dResult Match3dMatcher::MatchFeatures(const SubmapFeatures& query, const SubmapFeatures& match,
                                            const UncertainPose& prior) const {
  Match3dResult r;
  r.result.modality = "3d";
  r.result.T_query_match = prior.T;
  r.result.cov = prior.cov;  // a rejection reports the prior, never NaN
  r.query_keypoints = static_cast<int>(query.size());
  r.match_keypoints = static_cast<int>(match.size());
  if (query.size() == 0 || match.size() == 0) return Rejected(r, "no_keypoints");
  const DescriptorMatches matches = config_.guided ? MatchDescriptorsGuided(query, match, prior, config_)
                                                  : MatchDescriptors(query, match, config_, config_.exact_search);
  r.correspondences = static_cast<int>(matches.correspondences->size());
  if (r.correspondences < config_.min_correspondences) return Rejected(r, "too_few_correspondences");
  std::vector<Hypothesis> hypotheses = GroupCorrespondences(query, match, matches.correspondences, config_);
  r.hypotheses = static_cast<int>(hypotheses.size());
  if (hypotheses.empty()) return Rejected(r, "no_cluster");
  GateByPrior(prior, config_, &hypotheses);
  const Hypothesis* best = nullptr;  // sorted most voted first: the first consistent one
  for (const auto& h : hypotheses) {
    r.consistent += h.consistent ? 1 : 0;
    if (h.consistent && !best) best = &h;
  }
  if (!best) return Rejected(r, "prior_inconsistent");
  r.votes = best->votes;
  r.mahalanobis2 = best->mahalanobis2;
  r.icp = RefineIcp(query, match, best->T_query_match, config_);
  r.result.T_query_match = r.icp.T_query_match;
  r.result.score = r.icp.fitness_m;
  if (!r.icp.converged) return Rejected(r, "icp_not_converged");
  if (r.icp.overlap < config_.min_overlap) return Rejected(r, "low_overlap");
  if (r.icp.fitness_m > config_.max_fitness_m) return Rejected(r, "icp_fitness");
  r.icp_mahalanobis2 = RefinedMahalanobis2(prior, {r.icp.T_query_match, r.icp.cov});
  if (r.icp_mahalanobis2 > ChiSquare6Quantile(config_.icp_prior_quantile)) return Rejected(r, "icp_prior_inconsistent");
  r.result.accepted = true;
  r.result.cov = r.icp.cov;
  return r;
}

std::unique_ptr<LoopMatcher> MakeMatch3dMatcher(const Match3dConfig& config,
                                                std::shared_ptr<Match3dFeatureCache> cache) {
  return std::make_unique<Match3dMatcher>(config, std::move(cache));
}

}  // namespace regolith::slam
