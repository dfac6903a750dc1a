#include "drivers/dds/vo_publisher.hpp"

namespace ravon::drivers::dds {

namespace {

template <typename Message>
struct TopicAndWriter {
  Topic<Message> topic;
  Writer<Message> writer;
};

template <typename Message>
hal::Result<TopicAndWriter<Message>> make_writer(const Participant& participant, const std::string& ros_name,
                                                 QosProfile profile) {
  auto name = dds_topic_name(ros_name);
  if (!name) return tl::unexpected(name.error());
  auto topic = Topic<Message>::create(participant, *name);
  if (!topic) return tl::unexpected(topic.error());
  auto writer = Writer<Message>::create(participant, *topic, profile);
  if (!writer) return tl::unexpected(writer.error());
  return TopicAndWriter<Message>{std::move(*topic), std::move(*writer)};
}

}  // namespace

hal::Result<VoPublisher> VoPublisher::create(const Participant& participant,
                                             const VoPublisherConfig& config) {
  auto pose = make_writer<OdometryMsg>(participant, config.pose_topic, QosProfile::kStream);
  if (!pose) return tl::unexpected(pose.error());
  // tf2's own broadcaster is reliable keep-last 100; the stream profile matches the same readers.
  auto tf = make_writer<TfMessageMsg>(participant, config.tf_topic, QosProfile::kStream);
  if (!tf) return tl::unexpected(tf.error());
  auto status = make_writer<VoStatusMsg>(participant, config.status_topic, QosProfile::kStatus);
  if (!status) return tl::unexpected(status.error());
  return VoPublisher({std::move(pose->topic), std::move(pose->writer)},
                     {std::move(tf->topic), std::move(tf->writer)},
                     {std::move(status->topic), std::move(status->writer)}, config.frames);
}

hal::Status VoPublisher::publish(const VoPose& pose) {
  OdometryMsg odometry{};
  to_ros_odometry(pose, frames_, odometry);
  const hal::Status odometry_written = pose_.writer.write(odometry);

  TransformStampedMsg transform{};
  to_ros_transform(pose, frames_, transform);
  TfMessageMsg tf{};
  tf.transforms._maximum = tf.transforms._length = 1;
  tf.transforms._buffer = &transform;  // borrowed: _release stays false
  const hal::Status tf_written = tf_.writer.write(tf);
  return odometry_written ? tf_written : odometry_written;
}

hal::Status VoPublisher::publish(const VoStatus& status) {
  VoStatusMsg message{};
  to_ros_vo_status(status, frames_.child, message);
  return status_.writer.write(message);
}

hal::Result<TimeHealthPublisher> TimeHealthPublisher::create(const Participant& participant,
                                                             const std::string& topic) {
  auto made = make_writer<TimeHealthMsg>(participant, topic, QosProfile::kStatus);
  if (!made) return tl::unexpected(made.error());
  return TimeHealthPublisher(std::move(made->topic), std::move(made->writer));
}

hal::Status TimeHealthPublisher::publish(const TimeHealth& health) {
  TimeHealthMsg message{};
  to_ros_time_health(health, message);
  return writer_.write(message);
}

}  // namespace ravon::drivers::dds
