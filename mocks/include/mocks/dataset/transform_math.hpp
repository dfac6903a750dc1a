#pragma once
// Conversions between hal::RigidTransform and the forms datasets write: 3x4 / 4x4 row-major matrices
// and unit quaternions.
#include <array>
#include <optional>
#include <string>

#include "hal/geometry.hpp"

namespace ravon::mocks::dataset {

struct Quaternion {
  double w = 1, x = 0, y = 0, z = 0;
};

hal::RigidTransform compose(const hal::RigidTransform& a_from_b, const hal::RigidTransform& b_from_c);
hal::RigidTransform inverse(const hal::RigidTransform& a_from_b);

// The first three rows of a row-major 3x4 or 4x4 matrix [R | t].
hal::RigidTransform transform_from_rows(const double* rows_3x4);

// Why `rotation` is not a rotation (not orthonormal within `tolerance`, or a reflection); empty when it is.
std::optional<std::string> rotation_problem(const std::array<double, 9>& rotation, double tolerance = 1e-4);

// The quaternion is normalised first; a zero quaternion gives the identity (callers reject it first).
std::array<double, 9> rotation_from_quaternion(const Quaternion& q);
Quaternion quaternion_from_rotation(const std::array<double, 9>& rotation);

}  // namespace ravon::mocks::dataset
