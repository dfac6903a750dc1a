#include "odometry_input/clock_health.hpp"

namespace ravon::odometry_input {

drivers::dds::TimeHealth clock_health(std::string clock, const timesync::ClockMapper& mapper,
                                      const timesync::MappedTime& last, hal::SystemTime now) {
  const timesync::ClockMapperStatistics& s = mapper.statistics();
  return {now,       std::move(clock), mapper.ready(), last.error_bound_ns, last.epoch,
          s.samples, s.outliers,       s.resets,       s.clock_steps};
}

void ClockHealthSnapshot::note(drivers::dds::TimeHealth health) {
  std::scoped_lock lock(mutex_);
  latest_ = std::move(health);
}

std::optional<drivers::dds::TimeHealth> ClockHealthSnapshot::at(hal::SystemTime now) const {
  std::scoped_lock lock(mutex_);
  if (!latest_) return std::nullopt;
  drivers::dds::TimeHealth health = *latest_;
  health.stamp = now;
  return health;
}

}  // namespace ravon::odometry_input
