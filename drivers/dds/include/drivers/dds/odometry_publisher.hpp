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

// Below this a twist variance ((m/s)^2, (rad/s)^2) would claim more than wheel odometry knows, and an
// exactly zero one breaks a filter.
inline constexpr double kMinTwistVariance = 1e-6;

// The velocity that carried the vehicle from `before` to `after`, in the frame of `before`, with its
// covariance: that of the motion between them (what the pose covariance grew by beyond what the pose
// before carried over) divided by the interval squared. No velocity and no covariance when the interval
// is not positive.
PlanarTwist finite_difference_twist(const hal::OdometrySample& before, const hal::OdometrySample& after);

}  // namespace ravon::drivers::dds
