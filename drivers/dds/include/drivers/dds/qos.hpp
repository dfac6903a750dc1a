#pragma once
// The two QoS profiles of ravon's topics (README.md, "QoS"):
//  - kStream for high-rate poses (wheel odometry, VO poses): best-effort, keep-last, volatile. A late
//    or lost pose is worth nothing once the next one is there, and a reliable stream would make a slow
//    reader hold the writer up. It matches a ROS 2 subscriber with rclcpp::SensorDataQoS().
//  - kStatus for low-rate state (VO status, time health): reliable, keep-last, transient-local, so a reader
//    that joins late (or restarts) still gets the latest state. A ROS 2 subscriber with the default QoS
//    (reliable, volatile) matches it.
#include <dds/dds.h>

#include <memory>

namespace ravon::drivers::dds {

enum class QosProfile { kStream, kStatus };

inline constexpr int kStreamHistoryDepth = 8;  // absorbs a burst between two takes of the reader
inline constexpr int kStatusHistoryDepth = 8;  // the latest states, one per clock or component

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr make_qos(QosProfile profile);

}  // namespace ravon::drivers::dds
