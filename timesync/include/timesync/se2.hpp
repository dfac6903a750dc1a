#pragma once
// SE(2) operations on hal::Pose2, with their covariance, for odometry interpolation and deltas.
#include <array>

#include "hal/geometry.hpp"

namespace ravon::timesync {

// Row-major 3x3 covariance over (x, y, yaw), as hal::OdometrySample holds it.
using Covariance3 = std::array<double, 9>;

double wrap_angle(double radians);                             // into (-pi, pi]
hal::Pose2 compose(const hal::Pose2& a, const hal::Pose2& b);  // a * b
hal::Pose2 inverse(const hal::Pose2& a);
hal::Pose2 between(const hal::Pose2& from, const hal::Pose2& to);  // from^-1 * to
// Moves along the constant-twist path from `a` to `b`: fraction 0 gives a, 1 gives b.
hal::Pose2 interpolate(const hal::Pose2& a, const hal::Pose2& b, double fraction);

// Covariance of between(from, to) for poses that integrate the same odometry (to = from * increment),
// expressed in from's frame. Cov(to) = J Cov(from) J^T + R Cov(increment) R^T is solved for Cov(increment);
// a negative variance (inconsistent input) is clamped to zero.
Covariance3 between_covariance(const hal::Pose2& from, const Covariance3& from_cov, const hal::Pose2& to,
                               const Covariance3& to_cov);

}  // namespace ravon::timesync
