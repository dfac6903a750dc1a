#pragma once
// A window pose as Ceres holds it: world_from_camera as (tx, ty, tz, qx, qy, qz, qw), perturbed on the left
// in the world frame: translation + dt, rotation Exp(dphi) * rotation. The factors of the window give their
// Jacobians in that 6-dimensional tangent space (in the first six of the seven ambient columns, the last
// left zero), and PoseManifold's PlusJacobian is the matching [I6; 0], so Ceres's product of the two is the
// tangent Jacobian itself. This keeps the analytic Jacobians short.
#include <ceres/manifold.h>

#include <Eigen/Geometry>
#include <array>

#include "vo/matrix6.hpp"

namespace ravon::vo {

using WindowPose = std::array<double, 7>;

WindowPose to_window_pose(const Eigen::Isometry3d& world_from_camera);
Eigen::Isometry3d to_isometry(const WindowPose& pose);
// The pose moved by a tangent step (dt, dphi).
Eigen::Isometry3d plus(const Eigen::Isometry3d& pose, const Vector6d& step);

class PoseManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace ravon::vo
