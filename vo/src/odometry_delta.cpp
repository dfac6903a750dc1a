#include "vo/odometry_delta.hpp"

#include <algorithm>
#include <cmath>

#include "vo/matrix6.hpp"
#include "vo/small_motion.hpp"

namespace ravon::vo {
namespace {

// Points in the camera at t-1 into the vehicle at t-1, on into the vehicle at t, then into the camera at t.
Eigen::Isometry3d to_camera(const Eigen::Isometry3d& vehicle_delta, const Eigen::Isometry3d& before,
                            const Eigen::Isometry3d& now) {
  return now.inverse() * vehicle_delta.inverse() * before;
}

}  // namespace

Eigen::Isometry3d vehicle_motion(const OdometryDelta& delta) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(delta.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  m.translation() = Eigen::Vector3d(delta.forward_m, delta.left_m, 0);
  return m;
}

MotionPrior camera_prior(const OdometryDelta& delta, const Eigen::Isometry3d& vehicle_from_camera,
                         const OdometryUncertainty& uncertainty) {
  return camera_prior(delta, vehicle_from_camera, vehicle_from_camera, uncertainty);
}

MotionPrior camera_prior(const OdometryDelta& delta, const Eigen::Isometry3d& vehicle_from_camera_before,
                         const Eigen::Isometry3d& vehicle_from_camera_now,
                         const OdometryUncertainty& uncertainty) {
  const Eigen::Isometry3d& before = vehicle_from_camera_before;
  const Eigen::Isometry3d& now = vehicle_from_camera_now;
  const Eigen::Isometry3d vehicle_delta = vehicle_motion(delta);
  MotionPrior prior;
  prior.camera_delta = to_camera(vehicle_delta, before, now);
  prior.age_s = delta.age_s;

  // Covariance of a right perturbation of the vehicle delta, order (x, y, z, roll, pitch, yaw).
  const double distance = std::hypot(delta.forward_m, delta.left_m);
  Matrix6d vehicle = Matrix6d::Zero();
  vehicle(0, 0) = delta.covariance(0, 0);
  vehicle(0, 1) = vehicle(1, 0) = delta.covariance(0, 1);
  vehicle(1, 1) = delta.covariance(1, 1);
  vehicle(0, 5) = vehicle(5, 0) = delta.covariance(0, 2);
  vehicle(1, 5) = vehicle(5, 1) = delta.covariance(1, 2);
  vehicle(5, 5) = delta.covariance(2, 2);
  const double tilt = uncertainty.tilt_sigma_rad_per_m * distance;
  const double lift = uncertainty.vertical_sigma_m_per_m * distance;
  vehicle(2, 2) += lift * lift;
  vehicle(3, 3) += tilt * tilt;
  vehicle(4, 4) += tilt * tilt;
  if (delta.interval_s > 0 && delta.age_s > 0) {
    // The vehicle moved on for age_s at the same speed since the sample.
    const double share = delta.age_s / delta.interval_s;
    vehicle(0, 0) += std::pow(delta.forward_m * share, 2);
    vehicle(1, 1) += std::pow(delta.left_m * share, 2);
    vehicle(5, 5) += std::pow(delta.yaw_rad * share, 2);
  }
  const double t2 = uncertainty.min_translation_sigma_m * uncertainty.min_translation_sigma_m;
  const double r2 = uncertainty.min_rotation_sigma_rad * uncertainty.min_rotation_sigma_rad;
  for (int i = 0; i < 3; ++i) {
    vehicle(i, i) = std::max(vehicle(i, i), t2);
    vehicle(i + 3, i + 3) = std::max(vehicle(i + 3, i + 3), r2);
  }

  // The linear map from the vehicle perturbation to a left perturbation of the camera delta, by
  // central differences (exact enough for these small angles, and free of sign-convention slips).
  Matrix6d jacobian;
  constexpr double kStep = 1e-6;
  const Eigen::Isometry3d inverse = prior.camera_delta.inverse();
  for (int i = 0; i < 6; ++i) {
    Vector6d e = Vector6d::Zero();
    e(i) = kStep;
    const Vector6d plus = log_small(to_camera(vehicle_delta * exp_small(e), before, now) * inverse);
    const Vector6d minus = log_small(to_camera(vehicle_delta * exp_small(-e), before, now) * inverse);
    jacobian.col(i) = (plus - minus) / (2 * kStep);
  }
  prior.covariance = jacobian * vehicle * jacobian.transpose();
  prior.has_wheels = true;
  prior.vehicle_delta = vehicle_delta;
  prior.vehicle_covariance = vehicle;
  prior.wheel_directions << jacobian.col(0), jacobian.col(5);
  return prior;
}

}  // namespace ravon::vo
