#pragma once
// ROS 2 topic names and their DDS names: ROS 2 puts a topic /vo/odom on the DDS topic "rt/vo/odom".
#include <string>
#include <string_view>

#include "hal/result.hpp"

namespace ravon::drivers::dds {

// The ROS 2 names of ravon's topics (README.md lists types and QoS).
inline constexpr std::string_view kWheelOdometryTopic = "/odom";
inline constexpr std::string_view kVoOdometryTopic = "/vo/odom";
inline constexpr std::string_view kVoStatusTopic = "/vo/status";
inline constexpr std::string_view kTimeHealthTopic = "/time_health";
inline constexpr std::string_view kTfTopic = "/tf";
inline constexpr std::string_view kLocalMapTopic = "/local_map";

// "/vo/odom" -> "rt/vo/odom". Refuses names that are not absolute ROS 2 names (a leading '/', then
// '/'-separated tokens of letters, digits and '_', none starting with a digit or empty).
hal::Result<std::string> dds_topic_name(std::string_view ros_name);

}  // namespace ravon::drivers::dds
