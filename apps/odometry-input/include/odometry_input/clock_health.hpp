#pragma once
// A device clock's mapping as /time_health reports it (drivers::dds::TimeHealth), and the latest such state
// of a feed's clock: written on the feed's writer thread after each sample, read from any.
#include <mutex>
#include <optional>
#include <string>

#include "drivers/dds/status_conversion.hpp"
#include "timesync/clock_mapper.hpp"

namespace ravon::odometry_input {

// `clock` names it ("camera", "dsp", "ptu"); `last` is the latest stamp it mapped.
drivers::dds::TimeHealth clock_health(std::string clock, const timesync::ClockMapper& mapper,
                                      const timesync::MappedTime& last, hal::SystemTime now);

class ClockHealthSnapshot {
 public:
  void note(drivers::dds::TimeHealth health);
  // Stamped `now`; absent before the first note.
  std::optional<drivers::dds::TimeHealth> at(hal::SystemTime now) const;

 private:
  mutable std::mutex mutex_;
  std::optional<drivers::dds::TimeHealth> latest_;
};

}  // namespace ravon::odometry_input
