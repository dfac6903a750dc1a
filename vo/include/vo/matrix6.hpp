#pragma once
// A rigid motion's 6-vector (translation, rotation) and its 6x6 covariance or information.
#include <Eigen/Core>

namespace ravon::vo {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

}  // namespace ravon::vo
