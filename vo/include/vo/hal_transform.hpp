#pragma once
// hal's plain rigid transform (row-major rotation + translation) as an Eigen isometry.
#include <Eigen/Geometry>
#include <cstddef>

#include "hal/geometry.hpp"

namespace ravon::vo {

inline Eigen::Isometry3d to_isometry(const hal::RigidTransform& t) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = t.rotation[static_cast<std::size_t>(3 * i + j)];
    m(i, 3) = t.translation[static_cast<std::size_t>(i)];
  }
  return m;
}

}  // namespace ravon::vo
