#pragma once
// The wheel-odometry trajectory at the frame times, for comparison with the VO's estimate (ravon-vo's
// wheels.tum beside its trajectory): the frames' odometry deltas chained from the first frame, so that a
// restarted odometry node (whose pose starts again at the identity) does not jump. A frame without a delta
// (FramePrior::vision_only) is left out and the chain continues from the last pose (the motion across a gap
// is lost, as the odometry lost it).
#include <Eigen/Geometry>
#include <optional>

#include "odometry_input/prior_builder.hpp"

namespace ravon::odometry_input {

enum class TrajectoryFrame {
  kVehicle,     // vehicle poses, vehicle frame at the first frame
  kLeftCamera,  // the left camera's poses, as the VO's estimate is written for KITTI
};

class WheelTrajectory {
 public:
  explicit WheelTrajectory(TrajectoryFrame frame = TrajectoryFrame::kVehicle,
                           const Eigen::Isometry3d& vehicle_from_camera = Eigen::Isometry3d::Identity());

  // Frame by frame, in time order: the first call sets the origin; later ones chain prior.delta. The pose
  // at this frame, in the frame the constructor chose; none for a frame without a delta.
  std::optional<Eigen::Isometry3d> add(const FramePrior& prior);

  std::size_t poses() const { return poses_; }
  std::size_t skipped() const { return skipped_; }

 private:
  TrajectoryFrame frame_;
  Eigen::Isometry3d vehicle_from_camera_;
  Eigen::Isometry3d vehicle_pose_ = Eigen::Isometry3d::Identity();
  bool started_ = false;
  std::size_t poses_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace ravon::odometry_input
