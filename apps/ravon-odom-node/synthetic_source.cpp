#include "synthetic_source.hpp"

#include <thread>

#include "drivers/dds/host_clock.hpp"

namespace ravon::odom_node {

using drivers::dds::host_now;

SyntheticSource::SyntheticSource(const SyntheticDriveConfig& drive, double rate_hz)
    : drive_(drive), period_ns_(static_cast<std::int64_t>(1e9 / rate_hz)), start_(host_now()) {}

hal::Result<hal::OdometrySample> SyntheticSource::next(std::chrono::milliseconds timeout) {
  const std::int64_t wait_ns = start_.ns + next_due_ns_ - host_now().ns;
  if (wait_ns > std::chrono::nanoseconds(timeout).count()) {
    std::this_thread::sleep_for(timeout);
    return hal::make_error(hal::ErrorCode::kTimeout, "the next synthetic sample is not due yet");
  }
  if (wait_ns > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait_ns));
  next_due_ns_ += period_ns_;
  ++samples_;
  const hal::HostTime now = host_now();
  return drive_.sample(now.ns - start_.ns, now);
}

drivers::dds::TimeHealth SyntheticSource::time_health(hal::SystemTime now) const {
  return {now, "synthetic", true, 0, 0, samples_, 0, 0, 0};
}

}  // namespace ravon::odom_node
