#include "drivers/dds/odometry_publisher.hpp"

#include <cmath>

namespace ravon::drivers::dds {

PlanarTwist finite_difference_twist(const hal::OdometrySample& before, const hal::OdometrySample& after) {
  const double dt_s =
      static_cast<double>(publication_stamp(after.stamps).ns - publication_stamp(before.stamps).ns) * 1e-9;
  if (!(dt_s > 0)) return {};
  const double dx = after.pose.x - before.pose.x;
  const double dy = after.pose.y - before.pose.y;
  const double c = std::cos(before.pose.yaw);
  const double s = std::sin(before.pose.yaw);
  const double dyaw = std::remainder(after.pose.yaw - before.pose.yaw, 2 * M_PI);
  return {(c * dx + s * dy) / dt_s, (-s * dx + c * dy) / dt_s, dyaw / dt_s};
}

hal::Result<OdometryPublisher> OdometryPublisher::create(const Participant& participant,
                                                         const OdometryPublisherConfig& config) {
  auto name = dds_topic_name(config.topic);
  if (!name) return tl::unexpected(name.error());
  auto topic = Topic<OdometryMsg>::create(participant, *name);
  if (!topic) return tl::unexpected(topic.error());
  auto writer = Writer<OdometryMsg>::create(participant, *topic, QosProfile::kStream);
  if (!writer) return tl::unexpected(writer.error());
  return OdometryPublisher(std::move(*topic), std::move(*writer), config.frames);
}

hal::Status OdometryPublisher::publish(const hal::OdometrySample& sample) {
  const PlanarTwist twist = previous_ ? finite_difference_twist(*previous_, sample) : PlanarTwist{};
  to_ros_odometry(sample, twist, frames_, message_);
  previous_ = sample;
  return writer_.write(message_);
}

}  // namespace ravon::drivers::dds
