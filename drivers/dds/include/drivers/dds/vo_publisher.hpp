#pragma once
// Publishes the visual odometry's results: poses as nav_msgs/Odometry on /vo/odom and the same pose as the
// transform frame -> child in a tf2_msgs/TFMessage on /tf (both stream QoS), and the status as
// ravon_msgs/VoStatus on /vo/status (status QoS). One thread at a time.
#include <string>

#include "drivers/dds/status_conversion.hpp"
#include "drivers/dds/topic.hpp"
#include "drivers/dds/topic_names.hpp"
#include "drivers/dds/vo_pose_conversion.hpp"

namespace ravon::drivers::dds {

struct VoPublisherConfig {
  std::string pose_topic{kVoOdometryTopic};  // ROS 2 names
  std::string status_topic{kVoStatusTopic};
  std::string tf_topic{kTfTopic};
  FrameIds frames;  // the VO's world frame (odom) and the vehicle (base_link)
};

class VoPublisher {
 public:
  static hal::Result<VoPublisher> create(const Participant& participant, const VoPublisherConfig& config);

  // The odometry, then the transform; the first failed write's error (each write blocks at most
  // kMaxBlockingTime).
  hal::Status publish(const VoPose& pose);
  hal::Status publish(const VoStatus& status);
  const FrameIds& frames() const { return frames_; }

 private:
  template <typename Message>
  struct Channel {
    Topic<Message> topic;
    Writer<Message> writer;
  };
  VoPublisher(Channel<OdometryMsg> pose, Channel<TfMessageMsg> tf, Channel<VoStatusMsg> status,
              FrameIds frames)
      : pose_(std::move(pose)), tf_(std::move(tf)), status_(std::move(status)), frames_(std::move(frames)) {}

  Channel<OdometryMsg> pose_;
  Channel<TfMessageMsg> tf_;
  Channel<VoStatusMsg> status_;
  FrameIds frames_;
};

// Publishes the state of this computer's device-clock mappings on /time_health (status QoS).
class TimeHealthPublisher {
 public:
  static hal::Result<TimeHealthPublisher> create(const Participant& participant,
                                                 const std::string& topic = std::string(kTimeHealthTopic));
  hal::Status publish(const TimeHealth& health);

 private:
  TimeHealthPublisher(Topic<TimeHealthMsg> topic, Writer<TimeHealthMsg> writer)
      : topic_(std::move(topic)), writer_(std::move(writer)) {}
  Topic<TimeHealthMsg> topic_;
  Writer<TimeHealthMsg> writer_;
};

}  // namespace ravon::drivers::dds
