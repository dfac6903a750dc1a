#pragma once
// The wheel-odometry trajectory at the frame times, for comparison with the VO's estimate (ravon-vo's
// wheels.tum beside its trajectory): the frames' odometry deltas chained from the first frame, so that a
// restarted odometry node (whose pose starts again at the identity) does not jump. A frame without a delta
// (FramePrior::vision_only) is left out and the chain continues from the last pose (the motion across a gap
// is lost, as the odometry lost it).
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "hal/result.hpp"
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

  // Frame by frame, in time order: the first call sets the origin; later ones chain prior.delta.
  void add(std::int64_t t_ns, const FramePrior& prior);

  const std::vector<std::int64_t>& t_ns() const { return t_ns_; }
  // In the frame the constructor chose.
  const std::vector<Eigen::Isometry3d>& poses() const { return poses_; }
  std::size_t skipped() const { return skipped_; }

  // TUM ("t x y z qx qy qz qw", t in seconds), through ravon-eval's trajectory_io.
  hal::Status write_tum(const std::filesystem::path& file) const;

 private:
  TrajectoryFrame frame_;
  Eigen::Isometry3d vehicle_from_camera_;
  Eigen::Isometry3d vehicle_pose_ = Eigen::Isometry3d::Identity();
  bool started_ = false;
  std::vector<std::int64_t> t_ns_;
  std::vector<Eigen::Isometry3d> poses_;
  std::size_t skipped_ = 0;
};

}  // namespace ravon::odometry_input
