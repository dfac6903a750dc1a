#include "drivers/dds/vo_pose_conversion.hpp"

#include <cmath>

#include "drivers/dds/quaternion.hpp"
#include "drivers/dds/ros_time.hpp"

namespace ravon::drivers::dds {

namespace {

void to_ros_pose(const VoPose& pose, PoseWithCovarianceMsg& out) {
  const auto& t = pose.world_from_body.translation;
  const Quaternion q = quaternion_from_rotation(pose.world_from_body.rotation);
  out.pose.position = {t[0], t[1], t[2]};
  out.pose.orientation = {q.x, q.y, q.z, q.w};
  for (std::size_t i = 0; i < pose.covariance.size(); ++i) out.covariance[i] = pose.covariance[i];
}

hal::Result<VoPose> from_ros_pose(const TimeMsg& stamp, const PoseWithCovarianceMsg& in, const char* type) {
  const auto refuse = [type](const char* why) {
    return hal::make_error(hal::ErrorCode::kInvalidData, std::string(type) + ": " + why);
  };
  const auto& p = in.pose.position;
  const auto& o = in.pose.orientation;
  bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(o.x) &&
                std::isfinite(o.y) && std::isfinite(o.z) && std::isfinite(o.w);
  for (const double c : in.covariance) finite = finite && std::isfinite(c);
  if (!finite) return refuse("the pose or its covariance has a value that is not finite");
  if (std::abs(std::sqrt(o.x * o.x + o.y * o.y + o.z * o.z + o.w * o.w) - 1) > kUnitQuaternionTolerance)
    return refuse("the orientation is not a unit quaternion");
  if (stamp.nanosec >= 1'000'000'000u) return refuse("header.stamp.nanosec is not below 1e9");

  VoPose pose;
  pose.stamp = from_ros_time(stamp);
  pose.world_from_body.translation = {p.x, p.y, p.z};
  pose.world_from_body.rotation = rotation_from_quaternion({o.x, o.y, o.z, o.w});
  for (std::size_t i = 0; i < pose.covariance.size(); ++i) pose.covariance[i] = in.covariance[i];
  return pose;
}

}  // namespace

void to_ros_odometry(const VoPose& pose, const FrameIds& frames, OdometryMsg& out) {
  out.header.stamp = to_ros_time(pose.stamp);
  out.header.frame_id = const_cast<char*>(frames.frame.c_str());  // dds_write only reads it
  out.child_frame_id = const_cast<char*>(frames.child.c_str());
  to_ros_pose(pose, out.pose);
  if (pose.twist) {
    const auto& [linear, angular, covariance] = *pose.twist;
    out.twist.twist.linear = {linear[0], linear[1], linear[2]};
    out.twist.twist.angular = {angular[0], angular[1], angular[2]};
    for (std::size_t i = 0; i < covariance.size(); ++i) out.twist.covariance[i] = covariance[i];
  } else {
    out.twist.twist = {};
    for (std::size_t i = 0; i < 36; ++i) out.twist.covariance[i] = i % 7 == 0 ? kUnobservedVariance : 0;
  }
}

void to_ros_transform(const VoPose& pose, const FrameIds& frames, TransformStampedMsg& out) {
  out.header.stamp = to_ros_time(pose.stamp);
  out.header.frame_id = const_cast<char*>(frames.frame.c_str());  // dds_write only reads it
  out.child_frame_id = const_cast<char*>(frames.child.c_str());
  const auto& t = pose.world_from_body.translation;
  const Quaternion q = quaternion_from_rotation(pose.world_from_body.rotation);
  out.transform.translation = {t[0], t[1], t[2]};
  out.transform.rotation = {q.x, q.y, q.z, q.w};
}

hal::Result<VoPose> vo_pose_from_ros(const OdometryMsg& message) {
  return from_ros_pose(message.header.stamp, message.pose, "nav_msgs/Odometry");
}

void to_ros_pose_stamped(const VoPose& pose, const std::string& frame, PoseWithCovarianceStampedMsg& out) {
  out.header.stamp = to_ros_time(pose.stamp);
  out.header.frame_id = const_cast<char*>(frame.c_str());  // dds_write only reads it
  to_ros_pose(pose, out.pose);
}

hal::Result<VoPose> vo_pose_from_ros(const PoseWithCovarianceStampedMsg& message) {
  return from_ros_pose(message.header.stamp, message.pose, "geometry_msgs/PoseWithCovarianceStamped");
}

}  // namespace ravon::drivers::dds
