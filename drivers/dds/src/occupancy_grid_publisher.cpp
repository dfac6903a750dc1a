#include "drivers/dds/occupancy_grid_publisher.hpp"

#include "drivers/dds/occupancy_grid_conversion.hpp"

namespace ravon::drivers::dds {

hal::Result<OccupancyGridPublisher> OccupancyGridPublisher::create(
    const Participant& participant, const OccupancyGridPublisherConfig& config) {
  auto name = dds_topic_name(config.topic);
  if (!name) return tl::unexpected(name.error());
  auto topic = Topic<OccupancyGridMsg>::create(participant, *name);
  if (!topic) return tl::unexpected(topic.error());
  auto writer = Writer<OccupancyGridMsg>::create(participant, *topic, QosProfile::kMap);
  if (!writer) return tl::unexpected(writer.error());
  return OccupancyGridPublisher(std::move(*topic), std::move(*writer));
}

hal::Status OccupancyGridPublisher::publish(const OccupancyGridMessage& grid) {
  if (auto valid = validate(grid); !valid) return valid;
  OccupancyGridMsg message{};
  to_ros_occupancy_grid(grid, message);
  return writer_.write(message);
}

}  // namespace ravon::drivers::dds
