#pragma once
// Publishes occupancy grids as nav_msgs/OccupancyGrid (the local obstacle map on /local_map) with the map
// QoS: reliable, keep-last 1, transient-local (qos.hpp). One thread at a time.
#include <chrono>
#include <string>

#include "drivers/dds/occupancy_grid.hpp"
#include "drivers/dds/topic.hpp"
#include "drivers/dds/topic_names.hpp"

namespace ravon::drivers::dds {

struct OccupancyGridPublisherConfig {
  std::string topic{kLocalMapTopic};  // the ROS 2 name; the DDS topic is "rt" + topic
};

class OccupancyGridPublisher {
 public:
  static hal::Result<OccupancyGridPublisher> create(const Participant& participant,
                                                    const OccupancyGridPublisherConfig& config);

  // validate()'s error for a grid it refuses (nothing is written), else the write's (blocks at most
  // kMaxBlockingTime).
  hal::Status publish(const OccupancyGridMessage& grid);
  hal::Status wait_for_subscribers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return writer_.wait_for_readers(count, timeout);
  }
  std::uint32_t subscribers() const { return writer_.matched(); }

 private:
  OccupancyGridPublisher(Topic<OccupancyGridMsg> topic, Writer<OccupancyGridMsg> writer)
      : topic_(std::move(topic)), writer_(std::move(writer)) {}

  Topic<OccupancyGridMsg> topic_;
  Writer<OccupancyGridMsg> writer_;
};

}  // namespace ravon::drivers::dds
