#include "published_odometry.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "drivers/dds/odometry_publisher.hpp"

namespace ravon::apps {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Symmetric, every eigenvalue at least `floor`.
vo::Matrix6d positive_definite(const vo::Matrix6d& m, double floor) {
  const vo::Matrix6d symmetric = 0.5 * (m + m.transpose());
  const Eigen::SelfAdjointEigenSolver<vo::Matrix6d> solver(symmetric);
  const Eigen::Matrix<double, 6, 1> values = solver.eigenvalues().cwiseMax(floor);
  const vo::Matrix6d out = solver.eigenvectors() * values.asDiagonal() * solver.eigenvectors().transpose();
  return 0.5 * (out + out.transpose());
}

std::array<double, 36> row_major(const vo::Matrix6d& m) {
  std::array<double, 36> out{};
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) out[static_cast<std::size_t>(i * 6 + j)] = m(i, j);
  }
  return out;
}

hal::RigidTransform to_hal(const Eigen::Isometry3d& pose) {
  hal::RigidTransform out;
  for (int i = 0; i < 3; ++i) {
    out.translation[static_cast<std::size_t>(i)] = pose.translation()[i];
    for (int j = 0; j < 3; ++j) out.rotation[static_cast<std::size_t>(i * 3 + j)] = pose.linear()(i, j);
  }
  return out;
}

}  // namespace

drivers::dds::VoPose PublishedOdometry::next(const PoseRecord& record) {
  drivers::dds::VoPose out;
  out.stamp = hal::SystemTime{record.t_ns};
  out.world_from_body = to_hal(record.vehicle_pose);
  const Eigen::Isometry3d& pose = record.vehicle_pose;

  if (!previous_pose_) {
    covariance_ = record.vehicle_covariance.value_or(vo::Matrix6d::Zero());
  } else {
    const Eigen::Isometry3d& before = *previous_pose_;
    // The covariance before, carried through the motion: a rotation error dphi of the pose before moves
    // this position by dphi x (t - t_before).
    vo::Matrix6d f = vo::Matrix6d::Identity();
    f.topRightCorner<3, 3>() = -skew(pose.translation() - before.translation());
    const vo::Matrix6d carried = f * covariance_ * f.transpose();
    // From the vehicle frames (before for the translation, now for the rotation) into the world's.
    vo::Matrix6d g = vo::Matrix6d::Zero();
    g.topLeftCorner<3, 3>() = before.linear();
    g.bottomRightCorner<3, 3>() = pose.linear();

    const Eigen::Isometry3d step = before.inverse() * pose;
    vo::Matrix6d step_covariance;
    if (record.vehicle_covariance) {
      covariance_ = *record.vehicle_covariance;
      step_covariance = g.transpose() * (covariance_ - carried) * g;
    } else {
      const double metres = step.translation().norm();
      step_covariance = vo::Matrix6d::Zero();
      step_covariance.diagonal().head<3>().setConstant(
          std::max(drift_.translation_variance_per_m * metres, drift_.min_translation_variance));
      step_covariance.diagonal().tail<3>().setConstant(
          std::max(drift_.rotation_variance_per_m * metres, drift_.min_rotation_variance));
      covariance_ = carried + g * step_covariance * g.transpose();
    }

    const double dt_s = static_cast<double>(record.t_ns - previous_t_ns_) * 1e-9;
    if (dt_s > 0) {
      const Eigen::AngleAxisd turn(step.linear());
      const Eigen::Vector3d linear = step.translation() / dt_s;
      const Eigen::Vector3d angular = turn.angle() * turn.axis() / dt_s;
      out.twist.emplace();
      for (int i = 0; i < 3; ++i) {
        out.twist->linear[static_cast<std::size_t>(i)] = linear[i];
        out.twist->angular[static_cast<std::size_t>(i)] = angular[i];
      }
      out.twist->covariance =
          row_major(positive_definite(step_covariance / (dt_s * dt_s), drivers::dds::kMinTwistVariance));
    }
  }
  covariance_ = positive_definite(covariance_, drivers::dds::kMinPoseVariance);
  out.covariance = row_major(covariance_);
  previous_pose_ = pose;
  previous_t_ns_ = record.t_ns;
  return out;
}

}  // namespace ravon::apps
