#include "odometry_input/wheel_trajectory.hpp"

#include "trajectory_io.hpp"

namespace ravon::odometry_input {

WheelTrajectory::WheelTrajectory(TrajectoryFrame frame, const Eigen::Isometry3d& vehicle_from_camera)
    : frame_(frame), vehicle_from_camera_(vehicle_from_camera) {}

void WheelTrajectory::add(std::int64_t t_ns, const FramePrior& prior) {
  if (started_) {
    if (!prior.delta) {
      ++skipped_;
      return;
    }
    vehicle_pose_ = vehicle_pose_ * vo::vehicle_motion(*prior.delta);
  }
  started_ = true;
  t_ns_.push_back(t_ns);
  poses_.push_back(frame_ == TrajectoryFrame::kVehicle
                       ? vehicle_pose_
                       : vehicle_from_camera_.inverse() * vehicle_pose_ * vehicle_from_camera_);
}

hal::Status WheelTrajectory::write_tum(const std::filesystem::path& file) const {
  return eval::write_tum(file, t_ns_, poses_);
}

}  // namespace ravon::odometry_input
