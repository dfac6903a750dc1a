#pragma once
#include <string_view>

#include "hal/result.hpp"

namespace ravon::drivers::dds::keystore {

// A ROS 2 enclave name: '/', then '/'-separated non-empty tokens of letters, digits and '_' ("/ravon/vo").
hal::Status check_enclave_name(std::string_view enclave);

// "/vo/odom" -> "rt/vo/odom", "/vo/*" -> "rt/vo/*"; and back, where the DDS name is a ROS 2 one.
hal::Result<std::string> dds_topic_expression(std::string_view ros_name);
std::string ros_topic_expression(std::string_view dds_name);

}  // namespace ravon::drivers::dds::keystore
