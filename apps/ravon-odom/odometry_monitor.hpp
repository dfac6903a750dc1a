#pragma once
// The bench view of the encoder DSP: frames in, decoded odometry and the stream's health out.
#include <cstdint>
#include <cstdio>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/wheel_odometry.hpp"
#include "hal/can_bus.hpp"

namespace ravon::apps::odom {

struct MonitorOptions {
  std::uint32_t print_every = 10;                 // print one pose of this many
  std::int64_t health_period_ns = 1'000'000'000;  // a health line at least this often (host time)
};

class OdometryMonitor {
 public:
  OdometryMonitor(drivers::can::WheelOdometry odometry, drivers::can::DspDecoderConfig decoder,
                  MonitorOptions options, std::FILE* out);

  void on_frame(const hal::CanFrame& frame);
  // One line: samples, missed, rejections by reason, and what the bus says of itself.
  void print_health(const hal::CanBus& bus);
  bool health_due(hal::HostTime now) const { return now.ns - last_health_ns_ >= options_.health_period_ns; }
  std::uint64_t samples() const { return decoder_.statistics().samples; }

 private:
  drivers::can::DspDecoder decoder_;
  drivers::can::WheelOdometry odometry_;
  MonitorOptions options_;
  std::FILE* out_;
  std::int64_t last_health_ns_ = 0;
};

}  // namespace ravon::apps::odom
