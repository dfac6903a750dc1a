#pragma once
// The QoS profiles of ravon's topics (README.md, "QoS"). All are reliable with keep-last history, so
// that a ROS 2 reader with the default QoS (reliable, volatile, keep-last 10) and one with
// rclcpp::SensorDataQoS() (best-effort, volatile, keep-last 5) both match every ravon writer:
//  - kStream for high-rate poses (wheel odometry, VO poses): volatile. A late pose is worth little once
//    the next one is there, so the writer keeps only the last few for retransmission.
//  - kStatus for low-rate state (VO status, time health): transient-local, so a reader that joins late
//    (or restarts) still gets the latest state.
//  - kMap for occupancy grids (/local_map): keep-last 1, transient-local, as nav2's Costmap2DPublisher
//    offers its costmaps. Each grid replaces the one before, so only the newest is worth resending; and a
//    map reader asks for transient-local (nav2's static layer and map saver by default), which a volatile
//    writer does not match (REQUESTED_INCOMPATIBLE_QOS, nothing received).
// A write blocks at most kMaxBlockingTime (then fails with a timeout), so that a reader that stops taking
// samples never holds the CAN thread or the VO up for longer.
#include <dds/dds.h>

#include <chrono>
#include <memory>

namespace ravon::drivers::dds {

enum class QosProfile { kStream, kStatus, kMap };

inline constexpr int kStreamHistoryDepth = 10;  // absorbs a burst between two takes of the reader
inline constexpr int kStatusHistoryDepth = 10;  // the latest states, one per clock or component
inline constexpr int kMapHistoryDepth = 1;      // the newest grid replaces the whole map
inline constexpr std::chrono::milliseconds kMaxBlockingTime{2};

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr make_qos(QosProfile profile);

}  // namespace ravon::drivers::dds
