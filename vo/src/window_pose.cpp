#include "vo/window_pose.hpp"

#include <algorithm>

namespace ravon::vo {
namespace {

Eigen::Quaterniond exp_rotation(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) return Eigen::Quaterniond(1, phi.x() / 2, phi.y() / 2, phi.z() / 2).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
}

}  // namespace

WindowPose to_window_pose(const Eigen::Isometry3d& world_from_camera) {
  const Eigen::Quaterniond q(world_from_camera.linear());
  const Eigen::Vector3d& t = world_from_camera.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

Eigen::Isometry3d to_isometry(const WindowPose& pose) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::Quaterniond(pose[6], pose[3], pose[4], pose[5]).normalized().toRotationMatrix();
  m.translation() = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  return m;
}

Eigen::Isometry3d plus(const Eigen::Isometry3d& pose, const Vector6d& step) {
  Eigen::Isometry3d m = pose;
  m.linear() = exp_rotation(step.tail<3>()).toRotationMatrix() * pose.linear();
  m.translation() += step.head<3>();
  return m;
}

bool PoseManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  const Eigen::Quaterniond q(x[6], x[3], x[4], x[5]);
  const Eigen::Quaterniond moved =
      (exp_rotation(Eigen::Vector3d(delta[3], delta[4], delta[5])) * q).normalized();
  for (int i = 0; i < 3; ++i) x_plus_delta[i] = x[i] + delta[i];
  x_plus_delta[3] = moved.x();
  x_plus_delta[4] = moved.y();
  x_plus_delta[5] = moved.z();
  x_plus_delta[6] = moved.w();
  return true;
}

bool PoseManifold::PlusJacobian(const double* /*x*/, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> j(jacobian);
  j.setZero();
  j.topRows<6>().setIdentity();
  return true;
}

bool PoseManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  const Eigen::Quaterniond qx(x[6], x[3], x[4], x[5]), qy(y[6], y[3], y[4], y[5]);
  const Eigen::AngleAxisd difference(qy * qx.conjugate());
  const Eigen::Vector3d phi = difference.axis() * difference.angle();
  for (int i = 0; i < 3; ++i) {
    y_minus_x[i] = y[i] - x[i];
    y_minus_x[i + 3] = phi[i];
  }
  return true;
}

bool PoseManifold::MinusJacobian(const double* /*x*/, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> j(jacobian);
  j.setZero();
  j.leftCols<6>().setIdentity();
  return true;
}

}  // namespace ravon::vo
