#include "slam/submap/submap_builder.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith::slam {
namespace {

/// Gravity-aligned frame at the body pose: z against gravity, x = body x made horizontal.
Eigen::Isometry3d GravityAligned(const OdometryEstimate& odom) {
  const Eigen::Matrix3d R = odom.T_odom_body.linear();
  const Eigen::Vector3d z = -(R * odom.gravity_body).normalized();
  Eigen::Vector3d x = R.col(0) - z * z.dot(R.col(0));
  if (x.norm() < 1e-6) x = R.col(1) - z * z.dot(R.col(1));  // body x vertical: use body y
  x.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, z.cross(x), z;
  T.translation() = odom.T_odom_body.translation();
  return T;
}

double RotationAngle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

}  // namespace

SubmapBuilder::SubmapBuilder(const SubmapBuilderConfig& config, const StereoCalibration& calib)
    : config_(config), calib_(calib), voxels_(config.voxel_leaf_m, config.min_voxel_frames) {
  std::string why;
  if (!config_.IsValid(&why) || !calib_.IsValid(&why)) throw std::invalid_argument("SubmapBuilder: " + why);
}

void SubmapBuilder::StartSubmap(const OdometryEstimate& odom) {
  auto submap = std::make_shared<Submap>();
  submap->id = next_submap_id_++;
  submap->T_world_submap = GravityAligned(odom);
  T_origin_submap_ = odom.T_odom_body.inverse() * submap->T_world_submap;
  const Matrix6d A = Adjoint(T_origin_submap_.inverse());  // right perturbation moved to the submap frame
  submap->cov_world_submap = A * odom.cov * A.transpose();
  submap->first_t_ns = odom.t_ns;
  current_ = submap;
  origin_ = odom;
}

std::shared_ptr<Submap> SubmapBuilder::Close(const std::string& reason) {
  std::shared_ptr<Submap> done = std::move(current_);
  done->cloud = voxels_.Centroids();
  done->close_reason = reason;
  voxels_.Clear();
  return done;
}

void SubmapBuilder::AddKeyframe(const DepthFrame& depth, const Eigen::Isometry3d& T_submap_body,
                                const Matrix6d& cov) {
  Keyframe kf;
  kf.id = next_keyframe_id_++;
  kf.submap_id = current_->id;
  kf.t_ns = depth.t_ns;
  kf.T_submap_kf = T_submap_body * calib_.T_body_cam;
  const Matrix6d A = Adjoint(calib_.T_body_cam.inverse());
  kf.cov_submap_kf = A * cov * A.transpose();
  ExtractKeyframeFeatures(depth.left, depth.disparity_px, calib_, config_.keyframe, &kf);
  current_->keyframes.push_back(std::move(kf));
}

// Empty when the frame can be added, else why not.
std::string SubmapBuilder::CheckInput(const DepthFrame& depth, const OdometryEstimate& odom) const {
  std::ostringstream why;
  if (!odom.valid) why << "odometry invalid at t_ns=" << odom.t_ns << ": " << odom.reason;
  else if (!depth.cloud_cam || depth.left.empty() || depth.disparity_px.empty())
    why << "depth frame at t_ns=" << depth.t_ns << " has no image, disparity or cloud";
  else if (depth.t_ns != odom.t_ns) why << "depth t_ns=" << depth.t_ns << " != odometry t_ns=" << odom.t_ns;
  else if (current_ && odom.t_ns <= last_.t_ns) why << "t_ns=" << odom.t_ns << " does not follow " << last_.t_ns;
  else if (const std::string bad = CovarianceError(odom.cov); !bad.empty())
    why << "odometry covariance at t_ns=" << odom.t_ns << " is not a covariance: " << bad;
  return why.str();
}

// Empty when the submap stays open. `!(σ <= bound)` so that a NaN σ closes it too.
std::string SubmapBuilder::CloseTrigger(double step_m, const Matrix6d& cov_rel) const {
  std::ostringstream trigger;
  const double position_sigma = WorstSigma(cov_rel.bottomRightCorner<3, 3>());
  const double rotation_sigma = WorstSigma(cov_rel.topLeftCorner<3, 3>());
  if (current_->path_length_m + step_m > config_.max_path_m)
    trigger << "path_length " << current_->path_length_m + step_m << " m > " << config_.max_path_m << " m";
  else if (!(position_sigma <= config_.max_position_sigma_m))
    trigger << "position_sigma " << position_sigma << " m > " << config_.max_position_sigma_m << " m";
  else if (!(rotation_sigma <= config_.max_rotation_sigma_rad))
    trigger << "rotation_sigma " << rotation_sigma << " rad > " << config_.max_rotation_sigma_rad << " rad";
  return trigger.str();
}

SubmapFrameResult SubmapBuilder::AddFrame(const DepthFrame& depth, const OdometryEstimate& odom,
                                          const Odometry& odometry) {
  SubmapFrameResult result;
  result.reason = CheckInput(depth, odom);
  if (!result.reason.empty()) return result;
  Matrix6d cov_rel = Matrix6d::Zero();  // Σ of T_origin_body, the motion since the submap origin
  if (current_) {
    const OdometryMotion motion = odometry.MotionSince(origin_.t_ns);
    std::string bad = motion.valid ? CovarianceError(motion.T_from_to.cov) : motion.reason;
    if (motion.valid && bad.empty() && motion.t_to_ns != odom.t_ns)
      bad = "odometry motion ends at t_ns=" + std::to_string(motion.t_to_ns) + ", not at this frame";
    if (!bad.empty()) {
      result.reason = "odometry motion since the submap origin at t_ns=" + std::to_string(origin_.t_ns) + ": " + bad;
      return result;
    }
    cov_rel = motion.T_from_to.cov;
  }
  result.accepted = true;
  double step_m = 0.0;
  if (current_) {
    step_m = (odom.T_odom_body.translation() - last_.T_odom_body.translation()).norm();
    // After a tracking loss the motion since the origin was dead-reckoned: a new submap starts.
    const std::string trigger = odom.reinitialized ? "tracking_lost" : CloseTrigger(step_m, cov_rel);
    if (!trigger.empty()) result.finished = Close(trigger);
  }
  if (!current_) {
    StartSubmap(odom);
    result.new_submap = true;
    if (result.finished) {  // odometry edge: previous origin -> this origin, motion in between only
      const Matrix6d A = Adjoint(T_origin_submap_.inverse());
      current_->T_prev_this = {result.finished->T_world_submap.inverse() * current_->T_world_submap,
                               A * cov_rel * A.transpose()};
    }
    cov_rel.setZero();
  } else {
    current_->path_length_m += step_m;
  }
  const Eigen::Isometry3d T_submap_body = current_->T_world_submap.inverse() * odom.T_odom_body;
  voxels_.Add(*depth.cloud_cam, T_submap_body * calib_.T_body_cam);
  current_->frames.push_back({odom.t_ns, T_submap_body});
  current_->last_t_ns = odom.t_ns;
  current_->cov_submap_last = cov_rel;
  const Eigen::Isometry3d T_kf_body = T_odom_last_kf_.inverse() * odom.T_odom_body;
  if (result.new_submap || T_kf_body.translation().norm() > config_.keyframe_translation_m ||
      RotationAngle(T_kf_body.linear()) > config_.keyframe_rotation_rad) {
    AddKeyframe(depth, T_submap_body, cov_rel);
    T_odom_last_kf_ = odom.T_odom_body;
    result.new_keyframe = true;
  }
  last_ = odom;
  return result;
}

std::shared_ptr<Submap> SubmapBuilder::Finish() {
  if (!current_) return nullptr;
  return Close("end_of_sequence");
}

}  // namespace regolith::slam
