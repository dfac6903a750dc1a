#pragma once
// Where wheel odometry comes from on this computer: a CAN bus with the encoder DSP (CanSource), or a
// program's own source (ravon-odom-node's synthetic drive). An OdometryFeed pulls it on its own thread.
#include <chrono>

#include "drivers/dds/status_conversion.hpp"
#include "hal/odometry.hpp"
#include "hal/result.hpp"

namespace ravon::odometry_input {

class OdometrySource {
 public:
  virtual ~OdometrySource() = default;
  // The next odometry sample with stamps.system set, waiting at most `timeout`: kTimeout when none came,
  // kInvalidData for a sample that was refused (the next one may do), kDisconnected while the bus is down,
  // kEndOfStream after the last sample of a finite source.
  virtual hal::Result<hal::OdometrySample> next(std::chrono::milliseconds timeout) = 0;
  // The state of the clock that stamps the samples, for /time_health.
  virtual drivers::dds::TimeHealth time_health(hal::SystemTime now) const = 0;
};

}  // namespace ravon::odometry_input
