#pragma once
// The synthetic drive played in real time at a fixed rate.
#include <cstdint>

#include "odometry_input/odometry_source.hpp"
#include "synthetic_drive.hpp"

namespace ravon::odom_node {

class SyntheticSource final : public odometry_input::OdometrySource {
 public:
  SyntheticSource(const SyntheticDriveConfig& drive, double rate_hz);

  hal::Result<hal::OdometrySample> next(std::chrono::milliseconds timeout) override;
  // The synthetic drive samples on the host clock itself: its mapping is exact and always ready.
  drivers::dds::TimeHealth time_health(hal::SystemTime now) const override;

 private:
  SyntheticDrive drive_;
  std::int64_t period_ns_;
  hal::HostTime start_;
  std::int64_t next_due_ns_ = 0;  // after start_
  std::uint64_t samples_ = 0;
};

}  // namespace ravon::odom_node
