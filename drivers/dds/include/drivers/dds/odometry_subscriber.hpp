#pragma once
// Receives wheel odometry (nav_msgs/Odometry) from another computer and hands each sample to the
// application, which writes it into the same odometry history a local CAN bus would feed. Gaps in the
// stream are found (StreamGapDetector) and reported, so the history does not interpolate across them.
//
// Threads: the subscriber runs one thread of its own that waits on the DDS reader; every handler runs on
// it, one at a time, and must not block for long. The destructor stops and joins it.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "drivers/dds/stream_gap_detector.hpp"
#include "drivers/dds/topic.hpp"
#include "drivers/dds/topic_names.hpp"
#include "hal/odometry.hpp"

namespace ravon::drivers::dds {

struct OdometrySubscriberConfig {
  std::string topic{kWheelOdometryTopic};  // the ROS 2 name; the DDS topic is "rt" + topic
  StreamGapConfig gaps;
};

struct OdometryReception {
  hal::HostTime received;   // when this host took the sample from DDS
  hal::SystemTime written;  // when the writer wrote it (DDS source timestamp, the writer's clock)
};

struct OdometryHandlers {
  std::function<void(const hal::OdometrySample&, const OdometryReception&)> on_sample;
  std::function<void(const StreamGap&)> on_gap;
  // A received message that was refused (the error names the field), or a DDS call that failed.
  std::function<void(const hal::Error&)> on_error;
};

struct OdometrySubscriberStatistics {
  std::uint64_t received = 0;
  std::uint64_t refused = 0;
  std::uint64_t gaps = 0;
  std::uint64_t lost_samples = 0;
};

class OdometrySubscriber {
 public:
  static hal::Result<std::unique_ptr<OdometrySubscriber>> create(const Participant& participant,
                                                                 const OdometrySubscriberConfig& config,
                                                                 OdometryHandlers handlers);
  OdometrySubscriber(const OdometrySubscriber&) = delete;
  OdometrySubscriber& operator=(const OdometrySubscriber&) = delete;
  ~OdometrySubscriber();

  hal::Status wait_for_publishers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return reader_.wait_for_writers(count, timeout);
  }
  OdometrySubscriberStatistics statistics() const;

 private:
  OdometrySubscriber(Topic<OdometryMsg> topic, Reader<OdometryMsg> reader, Entity waitset, Entity wake,
                     const OdometrySubscriberConfig& config, OdometryHandlers handlers);
  void run();
  void take_available();
  void receive(const OdometryMsg& message, const dds_sample_info_t& info);

  Topic<OdometryMsg> topic_;
  Reader<OdometryMsg> reader_;
  Entity waitset_;
  Entity wake_;  // a guard condition: raised to stop the thread
  OdometryHandlers handlers_;
  StreamGapDetector gaps_;
  std::int64_t wait_ns_;
  std::optional<hal::OdometrySample> previous_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> refused_{0};
  std::atomic<std::uint64_t> gap_count_{0};
  std::atomic<std::uint64_t> lost_samples_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: started when everything above exists
};

}  // namespace ravon::drivers::dds
