#pragma once
// Where ravon-odom-node's wheel odometry comes from: a synthetic drive, or a CAN bus with the encoder DSP.
#include <chrono>

#include "drivers/dds/status_conversion.hpp"
#include "hal/odometry.hpp"
#include "hal/result.hpp"

namespace ravon::odom_node {

class OdometrySource {
 public:
  virtual ~OdometrySource() = default;
  // The next odometry sample, waiting at most `timeout` (kTimeout when none came).
  virtual hal::Result<hal::OdometrySample> next(std::chrono::milliseconds timeout) = 0;
  // The state of the clock that stamps the samples, for /time_health.
  virtual drivers::dds::TimeHealth time_health(hal::SystemTime now) const = 0;
};

}  // namespace ravon::odom_node
