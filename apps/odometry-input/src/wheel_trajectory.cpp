#include "odometry_input/wheel_trajectory.hpp"

namespace ravon::odometry_input {

WheelTrajectory::WheelTrajectory(TrajectoryFrame frame, const Eigen::Isometry3d& vehicle_from_camera)
    : frame_(frame), vehicle_from_camera_(vehicle_from_camera) {}

std::optional<Eigen::Isometry3d> WheelTrajectory::add(const FramePrior& prior) {
  if (started_) {
    if (!prior.delta) {
      ++skipped_;
      return std::nullopt;
    }
    vehicle_pose_ = vehicle_pose_ * vo::vehicle_motion(*prior.delta);
  }
  started_ = true;
  ++poses_;
  return frame_ == TrajectoryFrame::kVehicle
             ? vehicle_pose_
             : vehicle_from_camera_.inverse() * vehicle_pose_ * vehicle_from_camera_;
}

}  // namespace ravon::odometry_input
