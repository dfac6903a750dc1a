#include "timesync/head_kinematics.hpp"

#include <cmath>
#include <cstddef>
#include <string>

namespace ravon::timesync {
namespace {

constexpr double kChainTolerance = 1e-6;

// hal's row-major rotation and translation; vo has the same conversion, which timesync may not include.
Eigen::Isometry3d isometry_of(const hal::RigidTransform& transform) {
  Eigen::Isometry3d isometry = Eigen::Isometry3d::Identity();
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column)
      isometry(row, column) = transform.rotation[static_cast<std::size_t>(3 * row + column)];
    isometry(row, 3) = transform.translation[static_cast<std::size_t>(row)];
  }
  return isometry;
}

Eigen::Vector3d vector_of(const std::array<double, 3>& axis) {
  return {axis[0], axis[1], axis[2]};
}

hal::Status chain_error(const std::string& what) {
  return hal::make_error(hal::ErrorCode::kConfig, "pan/tilt chain: " + what);
}

hal::Status check_axis(const std::array<double, 3>& axis, const char* name) {
  const Eigen::Vector3d vector = vector_of(axis);
  if (!vector.allFinite()) return chain_error(std::string(name) + " is not finite");
  if (std::abs(vector.norm() - 1) > kChainTolerance)
    return chain_error(std::string(name) + " must have unit length, got length " +
                       std::to_string(vector.norm()));
  return {};
}

hal::Status check_transform(const hal::RigidTransform& transform, const char* name) {
  const Eigen::Isometry3d isometry = isometry_of(transform);
  if (!isometry.matrix().allFinite()) return chain_error(std::string(name) + " is not finite");
  const Eigen::Matrix3d rotation = isometry.linear();
  const bool orthonormal =
      (rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <=
      kChainTolerance;
  if (!orthonormal || std::abs(rotation.determinant() - 1) > kChainTolerance)
    return chain_error(std::string(name) + ".rotation is not a rotation (orthonormal, determinant +1)");
  return {};
}

hal::Status check_limits(double min_rad, double max_rad, const char* joint) {
  if (!std::isfinite(min_rad) || !std::isfinite(max_rad))
    return chain_error(std::string(joint) + " limits are not finite");
  if (min_rad > max_rad) {
    return chain_error(std::string(joint) + " limits are swapped: min " + std::to_string(min_rad) +
                       " rad is above max " + std::to_string(max_rad) + " rad");
  }
  return {};
}

}  // namespace

Eigen::Isometry3d vehicle_from_camera(const hal::PanTiltChain& chain, double pan_rad, double tilt_rad) {
  return isometry_of(chain.vehicle_from_base) * Eigen::AngleAxisd(pan_rad, vector_of(chain.pan_axis)) *
         isometry_of(chain.pan_from_tilt_joint) * Eigen::AngleAxisd(tilt_rad, vector_of(chain.tilt_axis)) *
         isometry_of(chain.tilt_from_camera);
}

hal::Status validate(const hal::PanTiltChain& chain) {
  for (const hal::Status& check :
       {check_transform(chain.vehicle_from_base, "vehicle_from_base"), check_axis(chain.pan_axis, "pan_axis"),
        check_transform(chain.pan_from_tilt_joint, "pan_from_tilt_joint"),
        check_axis(chain.tilt_axis, "tilt_axis"), check_transform(chain.tilt_from_camera, "tilt_from_camera"),
        check_limits(chain.pan_min_rad, chain.pan_max_rad, "pan"),
        check_limits(chain.tilt_min_rad, chain.tilt_max_rad, "tilt")}) {
    if (!check) return check;
  }
  return {};
}

}  // namespace ravon::timesync
