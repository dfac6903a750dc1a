#pragma once
// Wheel odometry as vo takes it (DESIGN.md step 5): the planar pose delta of the vehicle between the
// frames at t-1 and t, in the vehicle frame at t-1, with its covariance. vo does not know where it came
// from. camera_prior() maps it through the camera-to-vehicle extrinsics into the rectified left camera
// frame, adding what planar odometry cannot see (pitch, roll and height changes on rough ground) and the
// motion that happens during the odometry sample's age.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vo/motion_prior.hpp"

namespace ravon::vo {

struct OdometryDelta {
  double forward_m = 0;  // the vehicle at t, seen from the vehicle at t-1
  double left_m = 0;
  double yaw_rad = 0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (forward, left, yaw)
  double interval_s = 0;  // t - (t-1); with the delta it gives the speed for the age term
  double age_s = 0;       // time from the newest odometry sample used to the frame
};

struct OdometryUncertainty {
  // Per metre driven: the ground's slopes tilt and lift the vehicle, which planar odometry does not model.
  double tilt_sigma_rad_per_m = 0.03;
  double vertical_sigma_m_per_m = 0.03;
  // Floors, so a standing vehicle still leaves room for vibration.
  double min_translation_sigma_m = 0.005;
  double min_rotation_sigma_rad = 0.001;
};

// The vehicle delta as a rigid transform: pose of the vehicle at t in the vehicle frame at t-1.
Eigen::Isometry3d vehicle_motion(const OdometryDelta& delta);

// The prior in the camera frame: camera_delta maps points in the camera frame at t-1 into the camera
// frame at t. Its covariance is of a left perturbation (translation, rotation) of camera_delta.
MotionPrior camera_prior(const OdometryDelta& delta, const Eigen::Isometry3d& vehicle_from_camera,
                         const OdometryUncertainty& uncertainty = {});
// The same for a camera that moves on the vehicle (a pan/tilt head): its extrinsics at t-1 and at t.
MotionPrior camera_prior(const OdometryDelta& delta, const Eigen::Isometry3d& vehicle_from_camera_before,
                         const Eigen::Isometry3d& vehicle_from_camera_now,
                         const OdometryUncertainty& uncertainty = {});

}  // namespace ravon::vo
