#pragma once
// A reader with the QoS a ROS 2 node gives its subscription, on a participant of the test's choosing, as
// rclcpp on rmw_cyclonedds would create it.
#include <array>
#include <string>

#include "drivers/dds/topic.hpp"
#include "drivers/dds/topic_names.hpp"

namespace ravon::dds_testing {

using drivers::dds::Entity;
using drivers::dds::Participant;
using drivers::dds::QosPtr;
using drivers::dds::Topic;
using drivers::dds::TopicMessage;

enum class Ros2Reader { kDefault, kSensorData, kKeepAllFull, kMap };

inline std::string name_of(Ros2Reader kind) {
  switch (kind) {
    case Ros2Reader::kDefault:
      return "Ros2Default";
    case Ros2Reader::kSensorData:
      return "SensorData";
    case Ros2Reader::kKeepAllFull:
      return "KeepAllFull";
    case Ros2Reader::kMap:
      return "Map";
  }
  return "?";
}

inline QosPtr reader_qos(Ros2Reader kind) {
  QosPtr qos(dds_create_qos());
  dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
  switch (kind) {
    case Ros2Reader::kDefault:
      dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 10);
      break;
    case Ros2Reader::kSensorData:
      dds_qset_reliability(qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 5);
      break;
    case Ros2Reader::kKeepAllFull:
      // Not a ROS 2 default, but the worst a reliable reader can do: refuse samples once 10 are untaken.
      dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, 0);
      dds_qset_resource_limits(qos.get(), 10, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
      break;
    case Ros2Reader::kMap:
      // rclcpp::QoS(1).transient_local().reliable(), as nav2 subscribes to its maps.
      dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
      break;
  }
  return qos;
}

// A reader as a ROS 2 node on another participant would create it.
template <TopicMessage Message>
class ForeignReader {
 public:
  ForeignReader(const Participant& participant, const std::string& ros_topic, Ros2Reader kind)
      : topic_(Topic<Message>::create(participant, drivers::dds::dds_topic_name(ros_topic).value()).value()) {
    const QosPtr qos = reader_qos(kind);
    reader_ =
        drivers::dds::adopt(dds_create_reader(participant.get(), topic_.get(), qos.get(), nullptr), "reader")
            .value();
  }

  // Takes every sample held, newest last.
  template <typename OnSample>
  std::size_t take(OnSample&& on_sample) {
    std::size_t taken = 0;
    for (;;) {
      std::array<void*, 16> samples{};
      std::array<dds_sample_info_t, 16> infos{};
      const dds_return_t n = dds_take(reader_.get(), samples.data(), infos.data(), 16, 16);
      if (n <= 0) return taken;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        on_sample(*static_cast<const Message*>(samples[i]));
        ++taken;
      }
      dds_return_loan(reader_.get(), samples.data(), n);
    }
  }

  std::uint32_t incompatible_qos() const {
    dds_requested_incompatible_qos_status_t status{};
    dds_get_requested_incompatible_qos_status(reader_.get(), &status);
    return status.total_count;
  }
  std::uint32_t matched_writers() const {
    dds_subscription_matched_status_t status{};
    dds_get_subscription_matched_status(reader_.get(), &status);
    return status.current_count;
  }

 private:
  Topic<Message> topic_;
  Entity reader_;
};

}  // namespace ravon::dds_testing
