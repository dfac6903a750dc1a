#pragma once
// A rigid motion as a 6-vector (translation, rotation vector) and back: the chart that the odometry's
// uncertainty and the gate compare small motions in (the translation is not coupled to the rotation, as in
// SE(3)'s log; for the motion between two frames the difference is negligible).
#include <Eigen/Geometry>

#include "vo/matrix6.hpp"

namespace ravon::vo {

inline Eigen::Isometry3d exp_small(const Vector6d& xi) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  const double angle = xi.tail<3>().norm();
  if (angle > 0) m.linear() = Eigen::AngleAxisd(angle, xi.tail<3>() / angle).toRotationMatrix();
  m.translation() = xi.head<3>();
  return m;
}

inline Vector6d log_small(const Eigen::Isometry3d& m) {
  const Eigen::AngleAxisd aa(m.linear());
  Vector6d xi;
  xi << m.translation(), aa.axis() * aa.angle();
  return xi;
}

}  // namespace ravon::vo
