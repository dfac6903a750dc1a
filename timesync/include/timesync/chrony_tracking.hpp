#pragma once
// chronyd's tracking state, as `chronyc -c tracking` prints it (one CSV line, chrony 4.x):
// ref id (hex), reference name, stratum, reference time (s since the epoch), system time offset (s),
// last offset (s), RMS offset (s), frequency (ppm), residual frequency (ppm), skew (ppm), root delay (s),
// root dispersion (s), update interval (s), leap status.
#include <cstdint>
#include <string>
#include <string_view>

#include "hal/result.hpp"

namespace ravon::timesync {

enum class LeapStatus { kNormal, kInsertSecond, kDeleteSecond, kNotSynchronised };

struct ChronyTracking {
  std::uint32_t reference_id = 0;
  std::string reference_name;
  int stratum = 0;
  double reference_time_s = 0;  // when the clock was last updated from its reference
  double system_offset_s = 0;   // positive: the system clock is fast of NTP time
  double last_offset_s = 0;
  double rms_offset_s = 0;
  double frequency_ppm = 0;
  double residual_frequency_ppm = 0;
  double skew_ppm = 0;
  double root_delay_s = 0;
  double root_dispersion_s = 0;
  double update_interval_s = 0;
  LeapStatus leap = LeapStatus::kNotSynchronised;
};

// Parses one line of `chronyc -c tracking`; an error names the field that did not parse.
hal::Result<ChronyTracking> parse_chrony_tracking(std::string_view line);

}  // namespace ravon::timesync
