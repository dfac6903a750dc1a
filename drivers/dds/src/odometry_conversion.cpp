#include "drivers/dds/odometry_conversion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "drivers/dds/quaternion.hpp"
#include "drivers/dds/ros_time.hpp"

namespace ravon::drivers::dds {

namespace {

// Rows/columns of (x, y, yaw) in ROS 2's (x, y, z, rot x, rot y, rot z).
constexpr std::array<std::size_t, 3> kPlanarToRos{0, 1, 5};
constexpr std::array<std::size_t, 3> kUnobservedRos{2, 3, 4};

std::array<double, 9> symmetric_floored(const std::array<double, 9>& c) {
  std::array<double, 9> out = c;
  for (std::size_t i = 0; i < 3; ++i) {
    out[i * 4] = std::max(c[i * 4], kMinPoseVariance);
    for (std::size_t j = i + 1; j < 3; ++j)
      out[i * 3 + j] = out[j * 3 + i] = 0.5 * (c[i * 3 + j] + c[j * 3 + i]);
  }
  return out;
}

bool all_finite(const double (&values)[36]) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

std::array<double, 36> ros_covariance_from_planar(const std::array<double, 9>& xy_yaw) {
  std::array<double, 36> ros{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) ros[kPlanarToRos[i] * 6 + kPlanarToRos[j]] = xy_yaw[i * 3 + j];
  }
  for (const std::size_t k : kUnobservedRos) ros[k * 6 + k] = kUnobservedVariance;
  return ros;
}

std::array<double, 9> planar_covariance_from_ros(const double (&ros)[36]) {
  std::array<double, 9> xy_yaw{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) xy_yaw[i * 3 + j] = ros[kPlanarToRos[i] * 6 + kPlanarToRos[j]];
  }
  return xy_yaw;
}

hal::SystemTime publication_stamp(const hal::Stamps& stamps) {
  return stamps.system.value_or(hal::SystemTime{stamps.host_arrival.ns});
}

void to_ros_odometry(const hal::OdometrySample& sample, const PlanarTwist& twist, const FrameIds& frames,
                     OdometryMsg& out) {
  out.header.stamp = to_ros_time(publication_stamp(sample.stamps));
  // Cyclone's C types hold char*; dds_write only reads them.
  out.header.frame_id = const_cast<char*>(frames.frame.c_str());
  out.child_frame_id = const_cast<char*>(frames.child.c_str());

  const Quaternion q = quaternion_from_yaw(sample.pose.yaw);
  out.pose.pose.position = {sample.pose.x, sample.pose.y, 0};
  out.pose.pose.orientation = {q.x, q.y, q.z, q.w};
  const std::array<double, 36> covariance = ros_covariance_from_planar(symmetric_floored(sample.covariance));
  for (std::size_t i = 0; i < covariance.size(); ++i) out.pose.covariance[i] = covariance[i];

  out.twist.twist.linear = {twist.forward_mps, twist.left_mps, 0};
  out.twist.twist.angular = {0, 0, twist.yaw_rate_rps};
  std::array<double, 36> twist_covariance{};
  if (twist.covariance) {
    twist_covariance = ros_covariance_from_planar(*twist.covariance);
  } else {
    for (std::size_t k = 0; k < 6; ++k) twist_covariance[k * 6 + k] = kUnobservedVariance;
  }
  for (std::size_t i = 0; i < twist_covariance.size(); ++i) out.twist.covariance[i] = twist_covariance[i];
}

hal::Result<hal::OdometrySample> from_ros_odometry(const OdometryMsg& message, hal::HostTime received) {
  const auto refuse = [](const std::string& why) {
    return hal::make_error(hal::ErrorCode::kInvalidData, "nav_msgs/Odometry: " + why);
  };
  const auto& position = message.pose.pose.position;
  const auto& o = message.pose.pose.orientation;
  if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z) ||
      !std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.z) || !std::isfinite(o.w))
    return refuse("pose.pose has a value that is not finite");
  if (!all_finite(message.pose.covariance)) return refuse("pose.covariance has a value that is not finite");
  const double norm = std::sqrt(o.x * o.x + o.y * o.y + o.z * o.z + o.w * o.w);
  if (std::abs(norm - 1) > kUnitQuaternionTolerance)
    return refuse("pose.pose.orientation is not a unit quaternion (norm " + std::to_string(norm) + ")");
  if (std::abs(o.x) > kPlanarTolerance || std::abs(o.y) > kPlanarTolerance)
    return refuse("pose.pose.orientation is not a rotation about z; a planar odometry sample cannot hold it");
  if (message.header.stamp.nanosec >= 1'000'000'000u)
    return refuse("header.stamp.nanosec " + std::to_string(message.header.stamp.nanosec) +
                  " is not below 1e9");

  hal::OdometrySample sample;
  sample.stamps.host_arrival = received;
  sample.stamps.system = from_ros_time(message.header.stamp);
  sample.pose = {position.x, position.y, yaw_from_quaternion({o.x, o.y, o.z, o.w})};
  sample.covariance = planar_covariance_from_ros(message.pose.covariance);
  for (std::size_t i = 0; i < 3; ++i) {
    if (sample.covariance[i * 3 + i] < 0)
      return refuse("pose.covariance has a negative variance at row " + std::to_string(kPlanarToRos[i]));
  }
  return sample;
}

}  // namespace ravon::drivers::dds
