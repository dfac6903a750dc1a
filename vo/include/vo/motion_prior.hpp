#pragma once
// A motion prediction from another sensor (wheel odometry), given to a step in the rectified left
// camera frame. The filtering stage uses it to seed the tracker and to gate tracks.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ravon::vo {

struct MotionPrior {
  Eigen::Isometry3d camera_delta = Eigen::Isometry3d::Identity();  // maps points at t-1 into the frame at t
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();  // translation, rotation
  double age_s = 0;  // time since the odometry sample the prediction is based on
  // The directions (as left perturbations of camera_delta) in which the wheels themselves can be wrong: the
  // forward distance and the yaw, which slipping, spinning and lifted wheels change. Zero where unknown.
  Eigen::Matrix<double, 6, 2> wheel_directions = Eigen::Matrix<double, 6, 2>::Zero();
  // The wheels' own measurement, for the window's odometry factor: the vehicle at t seen from the vehicle
  // at t-1, and the covariance of a right perturbation of it in (x, y, z, roll, pitch, yaw), the planar
  // odometry's own terms plus the soft ones for what it cannot see. Absent for a prior not from wheels.
  bool has_wheels = false;
  Eigen::Isometry3d vehicle_delta = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> vehicle_covariance = Eigen::Matrix<double, 6, 6>::Identity();
};

}  // namespace ravon::vo
