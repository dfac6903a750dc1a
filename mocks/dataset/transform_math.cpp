#include "mocks/dataset/transform_math.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace ravon::mocks::dataset {
namespace {

using RowMatrix3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

RowMatrix3 to_eigen(const std::array<double, 9>& rotation) {
  return RowMatrix3(rotation.data());
}

std::array<double, 9> from_eigen(const RowMatrix3& m) {
  std::array<double, 9> rotation{};
  Eigen::Map<RowMatrix3>(rotation.data()) = m;
  return rotation;
}

}  // namespace

hal::RigidTransform compose(const hal::RigidTransform& a_from_b, const hal::RigidTransform& b_from_c) {
  const RowMatrix3 r_ab = to_eigen(a_from_b.rotation);
  const Eigen::Vector3d t_ab(a_from_b.translation.data());
  const Eigen::Vector3d t_bc(b_from_c.translation.data());
  hal::RigidTransform a_from_c;
  a_from_c.rotation = from_eigen(r_ab * to_eigen(b_from_c.rotation));
  Eigen::Map<Eigen::Vector3d>(a_from_c.translation.data()) = r_ab * t_bc + t_ab;
  return a_from_c;
}

hal::RigidTransform inverse(const hal::RigidTransform& a_from_b) {
  const RowMatrix3 r_ba = to_eigen(a_from_b.rotation).transpose();
  hal::RigidTransform b_from_a;
  b_from_a.rotation = from_eigen(r_ba);
  Eigen::Map<Eigen::Vector3d>(b_from_a.translation.data()) =
      -(r_ba * Eigen::Vector3d(a_from_b.translation.data()));
  return b_from_a;
}

hal::RigidTransform transform_from_rows(const double* rows_3x4) {
  hal::RigidTransform transform;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) transform.rotation[row * 3 + col] = rows_3x4[row * 4 + col];
    transform.translation[row] = rows_3x4[row * 4 + 3];
  }
  return transform;
}

std::optional<std::string> rotation_problem(const std::array<double, 9>& rotation, double tolerance) {
  const RowMatrix3 r = to_eigen(rotation);
  const double orthogonality = (r * r.transpose() - RowMatrix3::Identity()).cwiseAbs().maxCoeff();
  if (!(orthogonality <= tolerance)) {
    return "the rotation is not orthonormal (R*R^T differs from I by " + std::to_string(orthogonality) + ")";
  }
  if (r.determinant() < 0) return std::string("the rotation is a reflection (determinant < 0)");
  return std::nullopt;
}

std::array<double, 9> rotation_from_quaternion(const Quaternion& q) {
  Eigen::Quaterniond quaternion(q.w, q.x, q.y, q.z);
  if (quaternion.norm() == 0) return from_eigen(RowMatrix3::Identity());
  quaternion.normalize();
  return from_eigen(quaternion.toRotationMatrix());
}

Quaternion quaternion_from_rotation(const std::array<double, 9>& rotation) {
  Eigen::Quaterniond q(to_eigen(rotation));
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;  // one sign for each rotation, so files compare equal
  return {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace ravon::mocks::dataset
