#pragma once
// The cross-product matrix: skew(v) * w == v.cross(w).
#include <Eigen/Core>

namespace ravon::vo {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace ravon::vo
