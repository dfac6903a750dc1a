#pragma once
// builtin_interfaces/Time <-> nanoseconds since the epoch. ROS 2 splits a stamp into sec and nanosec,
// with nanosec in [0, 1e9) also before the epoch.
#include <cstdint>

#include "drivers/dds/message_types.hpp"
#include "hal/time.hpp"

namespace ravon::drivers::dds {

TimeMsg to_ros_time(hal::SystemTime time);
hal::SystemTime from_ros_time(const TimeMsg& time);

}  // namespace ravon::drivers::dds
