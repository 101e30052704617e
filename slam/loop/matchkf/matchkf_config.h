#pragma once
// Every threshold of the keyframe matcher (paper §IV-B, issue 8). Defaults are the paper's except
// steps 1–2, which are off by default (window_keyframes 1, global_ratio 0) by measurement: on the
// quick lab and lab_long runs the paper's window (3 keyframes, 0.6) and global ratio (0.6) rejected
// 1 of 2 and 1 of 4 revisits that steps 3–7 accept correctly, and no wrong one (precision was 1.0
// without them). For the paper's behaviour set window_keyframes: 3, global_ratio: 0.6.
#include <cmath>
#include <string>

#include "slam/common/config_fields.h"

namespace regolith::slam {

struct MatchKfConfig {
  double window_ratio = 0.6;             ///< step 1: window scores must exceed this share of the best [-]
  int window_keyframes = 1;              ///< step 1: window around the best keyframe [keyframes]
  double global_ratio = 0.0;             ///< step 2: accept s > ratio·(s_max − s_min) + s_min [-]
  int max_hamming = 50;                  ///< step 3: ORB match distance cap [bits]
  double nn_ratio = 0.75;                ///< step 3: best/second-best distance ratio, 1 = off (ORB-SLAM SearchByBoW) [-]
  int direct_index_level = 2;            ///< step 3: vocabulary level of the direct index (0 = root) [level]
  int min_matches = 12;                  ///< step 3: fewer matched pairs with depth is too_few_matches [pairs]
  double ransac_reprojection_px = 2.0;   ///< step 4: RANSAC inlier reprojection error [px]
  int ransac_iterations = 500;           ///< step 4: RANSAC iterations [-]
  double ransac_confidence = 0.999;      ///< step 4: RANSAC confidence [-]
  std::string pnp_method = "ap3p";       ///< step 4: minimal solver, ap3p or p3p
  double min_inlier_ratio = 0.6;         ///< step 4: reject below this inlier share [-]
  double depth_tolerance_m = 0.1;        ///< step 5: |z₁ − (R₃·X₀ + t_z)| below this is coherent [m]
  double min_depth_coherent_ratio = 0.75;  ///< step 5: coherent share of the inliers needed [-]
  double pixel_sigma_px = 1.0;           ///< step 6: feature position σ of the reprojection residual [px]
  /// step 6: 1σ disparity error of the keyframes' depths [px], carried into the residual's weight
  /// and so into the covariance (σ_z = z²·σ_d/(f·b), as stereo_depth.disparity_sigma_px); 0 = exact depths
  double disparity_sigma_px = 0.25;
  double cauchy_scale = 1.0;             ///< step 6: Cauchy loss scale of the σ-normalised residual [-]
  int refine_iterations = 50;            ///< step 6: Gauss–Newton (LM) iterations cap [-]
  double max_roll_pitch_rad = 3.0 * M_PI / 180.0;  ///< step 7: induced submap roll/pitch cap [rad]
  /// step 8: the constraint's worst 1σ rotation above this is rejected as uncertain [rad]. The
  /// default is the loop truth's correctness tolerance (max_angle_error_deg 3°).
  double max_sigma_rotation_rad = 3.0 * M_PI / 180.0;
  /// step 8: ... and its worst 1σ position above this [m] (loop truth max_position_error_m 0.3 m).
  double max_sigma_position_m = 0.3;
  int max_verified_pairs = 5;            ///< keyframe pairs per candidate geometrically verified, best score first [pairs]
  /// The vocabulary file (ours or DBoW2 text); "" = the shipped default (DefaultVocabularyPath).
  /// A run input like the dataset folder (`--vocabulary FILE`), so not a YAML key: the harness
  /// writes the file in effect into config.yaml as `vocabulary:`.
  std::string vocabulary_file;
  template <class V>
  void VisitFields(V& v) {
    using config::Bound;
    v.Num("window_ratio", window_ratio, "-", Bound::Open(0, 1), "step 1: window scores must exceed this share of the best");
    v.Num("window_keyframes", window_keyframes, "keyframes", Bound::Closed(1, 15), "step 1: window around the best keyframe (odd)");
    v.Num("global_ratio", global_ratio, "-", Bound::ClosedOpen(0, 1), "step 2: accept s > ratio·(s_max − s_min) + s_min");
    v.Num("max_hamming", max_hamming, "bits", Bound::Closed(0, 256), "step 3: ORB match Hamming distance cap");
    v.Num("nn_ratio", nn_ratio, "-", Bound::OpenClosed(0, 1), "step 3: best/second-best distance ratio, 1 = off");
    v.Num("direct_index_level", direct_index_level, "level", Bound::Closed(0, 8), "step 3: vocabulary level of the direct index (0 = root)");
    v.Num("min_matches", min_matches, "pairs", Bound::Closed(4, 100000), "step 3: fewer matched pairs with depth is too_few_matches");
    v.Num("ransac_reprojection_px", ransac_reprojection_px, "px", Bound::Positive(), "step 4: RANSAC inlier reprojection error");
    v.Num("ransac_iterations", ransac_iterations, "-", Bound::Closed(1, 100000), "step 4: RANSAC iterations");
    v.Num("ransac_confidence", ransac_confidence, "-", Bound::Open(0, 1), "step 4: RANSAC confidence");
    v.Choice("pnp_method", pnp_method, {"ap3p", "p3p"}, "step 4: minimal solver inside RANSAC");
    v.Num("min_inlier_ratio", min_inlier_ratio, "-", Bound::Closed(0, 1), "step 4: reject below this inlier share");
    v.Num("depth_tolerance_m", depth_tolerance_m, "m", Bound::Positive(), "step 5: depth difference counted as coherent");
    v.Num("min_depth_coherent_ratio", min_depth_coherent_ratio, "-", Bound::Closed(0, 1), "step 5: coherent share of the inliers needed");
    v.Num("pixel_sigma_px", pixel_sigma_px, "px", Bound::Positive(), "step 6: feature position σ of the reprojection residual");
    v.Num("disparity_sigma_px", disparity_sigma_px, "px", Bound::NonNegative(), "step 6: 1σ disparity error of the keyframe depths, weighs the residual and enters the covariance (0 = exact depths)");
    v.Num("cauchy_scale", cauchy_scale, "-", Bound::Positive(), "step 6: Cauchy loss scale of the σ-normalised residual");
    v.Num("refine_iterations", refine_iterations, "-", Bound::Closed(1, 1000), "step 6: Gauss–Newton (LM) iterations cap");
    v.Angle("max_roll_pitch_deg", max_roll_pitch_rad, Bound::OpenClosed(0, 90), "step 7: induced submap roll/pitch cap");
    v.Angle("max_sigma_rotation_deg", max_sigma_rotation_rad, Bound::OpenClosed(0, 180), "step 8: reject as uncertain a constraint whose worst 1 sigma rotation is above this");
    v.Num("max_sigma_position_m", max_sigma_position_m, "m", Bound::Positive(), "step 8: ... or whose worst 1 sigma position is above this");
    v.Num("max_verified_pairs", max_verified_pairs, "pairs", Bound::Closed(1, 1000), "keyframe pairs per candidate verified, best score first");
  }
  bool IsValid(std::string* why) const;  ///< = config::Validate + an odd window
};

}  // namespace regolith::slam
