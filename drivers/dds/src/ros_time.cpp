#include "drivers/dds/ros_time.hpp"

namespace ravon::drivers::dds {

namespace {
constexpr std::int64_t kNsPerSecond = 1'000'000'000;
}

TimeMsg to_ros_time(hal::SystemTime time) {
  std::int64_t sec = time.ns / kNsPerSecond;
  std::int64_t nanosec = time.ns % kNsPerSecond;
  if (nanosec < 0) {
    nanosec += kNsPerSecond;
    --sec;
  }
  return TimeMsg{static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(nanosec)};
}

hal::SystemTime from_ros_time(const TimeMsg& time) {
  return hal::SystemTime{static_cast<std::int64_t>(time.sec) * kNsPerSecond +
                         static_cast<std::int64_t>(time.nanosec)};
}

}  // namespace ravon::drivers::dds
