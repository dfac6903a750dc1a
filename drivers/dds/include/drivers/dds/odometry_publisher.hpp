#pragma once
// Publishes wheel odometry as nav_msgs/Odometry on a stream topic (reliable, keep-last, volatile; qos.hpp).
// One thread at a time.
#include <chrono>
#include <optional>
#include <string>

#include "drivers/dds/odometry_conversion.hpp"
#include "drivers/dds/topic.hpp"
#include "drivers/dds/topic_names.hpp"

namespace ravon::drivers::dds {

struct OdometryPublisherConfig {
  std::string topic{kWheelOdometryTopic};  // the ROS 2 name; the DDS topic is "rt" + topic
  FrameIds frames;
};

class OdometryPublisher {
 public:
  static hal::Result<OdometryPublisher> create(const Participant& participant,
                                               const OdometryPublisherConfig& config);

  // The twist is the finite difference to the sample published before (zero for the first).
  hal::Status publish(const hal::OdometrySample& sample);
  hal::Status wait_for_subscribers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return writer_.wait_for_readers(count, timeout);
  }
  std::uint32_t subscribers() const { return writer_.matched(); }

 private:
  OdometryPublisher(Topic<OdometryMsg> topic, Writer<OdometryMsg> writer, FrameIds frames)
      : topic_(std::move(topic)), writer_(std::move(writer)), frames_(std::move(frames)) {}

  Topic<OdometryMsg> topic_;
  Writer<OdometryMsg> writer_;
  FrameIds frames_;
  std::optional<hal::OdometrySample> previous_;
  OdometryMsg message_{};
};

// The velocity that carried the vehicle from `before` to `after`, in the frame of `before`.
PlanarTwist finite_difference_twist(const hal::OdometrySample& before, const hal::OdometrySample& after);

}  // namespace ravon::drivers::dds
