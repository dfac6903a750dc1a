#include "drivers/dds/status_conversion.hpp"

#include "drivers/dds/ros_time.hpp"

namespace ravon::drivers::dds {

void to_ros_vo_status(const VoStatus& status, const std::string& frame, VoStatusMsg& out) {
  out.header.stamp = to_ros_time(status.stamp);
  out.header.frame_id = const_cast<char*>(frame.c_str());  // dds_write only reads it
  out.tracked = status.tracked;
  out.wrong_flow = status.wrong_flow;
  out.inliers = status.inliers;
  out.wrong_flow_share = status.tracked == 0
                             ? 0.0f
                             : static_cast<float>(static_cast<double>(status.wrong_flow) / status.tracked);
  out.health = static_cast<std::uint8_t>(status.health);
  out.vision_only = status.vision_only;
  out.prior_distrusted = status.prior_distrusted;
  out.camera_lost = status.camera_lost;
  out.receive_to_pose_ns = status.receive_to_pose_ns;
}

hal::Result<VoStatus> vo_status_from_ros(const VoStatusMsg& message) {
  if (message.health > static_cast<std::uint8_t>(VoHealth::kLost))
    return hal::make_error(
        hal::ErrorCode::kInvalidData,
        "ravon_msgs/VoStatus: health " + std::to_string(message.health) + " is not a known value");
  if (message.wrong_flow > message.tracked || message.inliers > message.tracked)
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           "ravon_msgs/VoStatus: wrong_flow or inliers exceed tracked (" +
                               std::to_string(message.tracked) + ")");
  if (message.receive_to_pose_ns < 0)
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           "ravon_msgs/VoStatus: receive_to_pose_ns is negative");
  return VoStatus{from_ros_time(message.header.stamp),
                  message.tracked,
                  message.wrong_flow,
                  message.inliers,
                  static_cast<VoHealth>(message.health),
                  message.vision_only,
                  message.prior_distrusted,
                  message.camera_lost,
                  message.receive_to_pose_ns};
}

void to_ros_time_health(const TimeHealth& health, TimeHealthMsg& out) {
  out.header.stamp = to_ros_time(health.stamp);
  out.header.frame_id = const_cast<char*>("");  // a clock has no frame; dds_write only reads it
  out.clock = const_cast<char*>(health.clock.c_str());
  out.ready = health.ready;
  out.error_bound_ns = health.error_bound_ns;
  out.epoch = health.epoch;
  out.samples = health.samples;
  out.outliers = health.outliers;
  out.resets = health.resets;
  out.clock_steps = health.clock_steps;
}

hal::Result<TimeHealth> time_health_from_ros(const TimeHealthMsg& message) {
  if (message.clock == nullptr || message.clock[0] == '\0')
    return hal::make_error(hal::ErrorCode::kInvalidData, "ravon_msgs/TimeHealth: clock is empty");
  if (message.error_bound_ns < 0)
    return hal::make_error(hal::ErrorCode::kInvalidData, "ravon_msgs/TimeHealth: error_bound_ns is negative");
  return TimeHealth{from_ros_time(message.header.stamp),
                    message.clock,
                    message.ready,
                    message.error_bound_ns,
                    message.epoch,
                    message.samples,
                    message.outliers,
                    message.resets,
                    message.clock_steps};
}

}  // namespace ravon::drivers::dds
