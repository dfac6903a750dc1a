#pragma once
// A visual-odometry pose (a value of drivers/dds: drivers never include vo) <-> nav_msgs/Odometry on
// /vo/odom, and <-> geometry_msgs/PoseWithCovarianceStamped for consumers that want the pose alone.
// The VO gives no velocity: the twist is zero with twist.covariance[0] = -1 ("unknown").
#include <array>
#include <string>

#include "drivers/dds/message_types.hpp"
#include "drivers/dds/odometry_conversion.hpp"
#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "hal/time.hpp"

namespace ravon::drivers::dds {

struct VoPose {
  hal::SystemTime stamp;                // the image time
  hal::RigidTransform world_from_body;  // full 3D
  // 6x6 row-major over (x, y, z, rot x, rot y, rot z), the ROS 2 order.
  std::array<double, 36> covariance{};
};

void to_ros_odometry(const VoPose& pose, const FrameIds& frames, OdometryMsg& out);
hal::Result<VoPose> vo_pose_from_ros(const OdometryMsg& message);

void to_ros_pose_stamped(const VoPose& pose, const std::string& frame, PoseWithCovarianceStampedMsg& out);
hal::Result<VoPose> vo_pose_from_ros(const PoseWithCovarianceStampedMsg& message);

}  // namespace ravon::drivers::dds
