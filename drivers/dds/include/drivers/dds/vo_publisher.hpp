#pragma once
// Publishes the visual odometry's results: poses as nav_msgs/Odometry on /vo/odom (stream QoS) and the
// per-frame status as ravon_msgs/VoStatus on /vo/status (status QoS). One thread at a time.
#include <string>

#include "drivers/dds/status_conversion.hpp"
#include "drivers/dds/topic.hpp"
#include "drivers/dds/topic_names.hpp"
#include "drivers/dds/vo_pose_conversion.hpp"

namespace ravon::drivers::dds {

struct VoPublisherConfig {
  std::string pose_topic{kVoOdometryTopic};  // ROS 2 names
  std::string status_topic{kVoStatusTopic};
  FrameIds frames{"vo_odom", "base_link"};  // the VO's world frame and the vehicle
};

class VoPublisher {
 public:
  static hal::Result<VoPublisher> create(const Participant& participant, const VoPublisherConfig& config);

  hal::Status publish(const VoPose& pose);
  hal::Status publish(const VoStatus& status);

 private:
  VoPublisher(Topic<OdometryMsg> pose_topic, Writer<OdometryMsg> pose_writer, Topic<VoStatusMsg> status_topic,
              Writer<VoStatusMsg> status_writer, FrameIds frames)
      : pose_topic_(std::move(pose_topic)),
        pose_writer_(std::move(pose_writer)),
        status_topic_(std::move(status_topic)),
        status_writer_(std::move(status_writer)),
        frames_(std::move(frames)) {}

  Topic<OdometryMsg> pose_topic_;
  Writer<OdometryMsg> pose_writer_;
  Topic<VoStatusMsg> status_topic_;
  Writer<VoStatusMsg> status_writer_;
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
