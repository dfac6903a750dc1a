#pragma once
// A visual-odometry pose (a value of drivers/dds: drivers never include vo) <-> nav_msgs/Odometry on
// /vo/odom, -> geometry_msgs/TransformStamped (header.frame_id -> child_frame_id, for /tf), and <->
// geometry_msgs/PoseWithCovarianceStamped for consumers that want the pose alone.
// A pose without a twist (the first) goes out with a zero twist and kUnobservedVariance on the twist
// covariance's diagonal, as the wheel odometry's first sample does.
#include <array>
#include <optional>
#include <string>

#include "drivers/dds/message_types.hpp"
#include "drivers/dds/odometry_conversion.hpp"
#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "hal/time.hpp"

namespace ravon::drivers::dds {

// Outside VoPose: clang decides whether a nested class with member initialisers is default-constructible
// before the enclosing class is complete, and std::optional<Twist>::emplace() then does not compile.
struct VoTwist {
  // In the body (child) frame, as nav_msgs/Odometry wants it: m/s and rad/s.
  std::array<double, 3> linear{}, angular{};
  // 6x6 row-major over (linear x, y, z, angular x, y, z).
  std::array<double, 36> covariance{};
};

struct VoPose {
  using Twist = VoTwist;
  hal::SystemTime stamp;                // the image time
  hal::RigidTransform world_from_body;  // full 3D
  // 6x6 row-major over (x, y, z, rot x, rot y, rot z), the ROS 2 order.
  std::array<double, 36> covariance{};
  std::optional<Twist> twist;
};

void to_ros_odometry(const VoPose& pose, const FrameIds& frames, OdometryMsg& out);
hal::Result<VoPose> vo_pose_from_ros(const OdometryMsg& message);

// `out`'s strings point into `frames`, which must outlive its use (a write).
void to_ros_transform(const VoPose& pose, const FrameIds& frames, TransformStampedMsg& out);

void to_ros_pose_stamped(const VoPose& pose, const std::string& frame, PoseWithCovarianceStampedMsg& out);
hal::Result<VoPose> vo_pose_from_ros(const PoseWithCovarianceStampedMsg& message);

}  // namespace ravon::drivers::dds
