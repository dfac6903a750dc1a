#pragma once
// The fused pose of each frame as /vo/odom carries it (drivers::dds::VoPose): the vehicle's pose in the
// odom frame (the vehicle where the run started), its covariance, and the twist between this pose and the
// one before with the twist's covariance.
//
// Covariance of the pose, ROS 2's 6x6 over (x, y, z, rot x, rot y, rot z) in the odom frame:
//  - the window estimator's (PoseRecord::vehicle_covariance) where it gives one. Its (dt, dphi) is a
//    translation added in the world frame and a rotation vector applied on the left in the world frame,
//    which is ROS 2's convention for a pose covariance (position, then rotation about the fixed axes of
//    header.frame_id), so the matrix goes out as it is;
//  - elsewhere (the two-frame estimator, and frames the window did not estimate, such as camera-lost ones)
//    the covariance before, carried through this frame's motion, plus the drift model's noise for the step
//    (DriftModel). So it grows with the distance driven, as dead reckoning does, and never goes back to
//    "unknown".
// Covariance of the twist: what the pose covariance grew by beyond what the pose before carried over,
// taken into the vehicle frame, over the interval squared. With the drift model that is exactly the
// model's step noise.
// Both matrices are made symmetric, and eigenvalues below drivers::dds::kMinPoseVariance or
// kMinTwistVariance are raised to it, so a reader always gets a positive definite matrix.
#include <Eigen/Geometry>
#include <optional>

#include "drivers/dds/vo_pose_conversion.hpp"
#include "pipeline_run.hpp"

namespace ravon::apps {

// The error of one step of the two-frame estimator as a random walk in the distance driven, a variance
// per metre: 0.006 m^2/m is 0.35 m (1 sigma) after 20 m, the 1.75 % drift the paper reports there;
// 6e-5 rad^2/m is 2 degrees of heading after 20 m. The floors are per frame, so a standing vehicle's
// covariance still grows a little, as a stationary estimate does.
struct DriftModel {
  double translation_variance_per_m = 0.006;
  double rotation_variance_per_m = 6e-5;
  double min_translation_variance = 1e-8;  // m^2 per frame
  double min_rotation_variance = 1e-10;    // rad^2 per frame
};

class PublishedOdometry {
 public:
  explicit PublishedOdometry(const DriftModel& drift = {}) : drift_(drift) {}

  // The next frame's message; records in order, their stamps strictly increasing.
  drivers::dds::VoPose next(const PoseRecord& record);

 private:
  DriftModel drift_;
  std::optional<Eigen::Isometry3d> previous_pose_;
  std::int64_t previous_t_ns_ = 0;
  vo::Matrix6d covariance_ = vo::Matrix6d::Zero();
};

}  // namespace ravon::apps
