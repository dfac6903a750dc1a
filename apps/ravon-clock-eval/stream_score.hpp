#pragma once
// Runs a ClockMapper over a stream and scores it against the truth: error = mapped - true time, which is
// (envelope - configured latency) - true, i.e. the envelope minus (true time + configured latency).
#include <cstdint>
#include <optional>
#include <vector>

#include "clock_stream.hpp"
#include "hal/result.hpp"
#include "timesync/clock_mapper.hpp"

namespace ravon::clock_eval {

struct Percentiles {
  double p50_us = 0;
  double p99_us = 0;
  double max_us = 0;
};

Percentiles percentiles_of(std::vector<double> abs_errors_us);
double median_of(std::vector<double> values);        // 0 when empty
double worst_of(const std::vector<double>& values);  // 0 when empty

struct ResetRecovery {
  // Samples after the reset (the reset sample counts as 1) until every later error stays within 1 ms, and
  // within 100 us (in samples and in seconds). Empty when it never gets there.
  std::optional<std::size_t> samples_to_1ms;
  std::optional<std::size_t> samples_to_100us;
  std::optional<double> seconds_to_100us;
};

struct StreamScore {
  Percentiles mapper;
  Percentiles naive;                        // host arrival minus the configured latency
  std::vector<double> scored_abs_error_us;  // the mapper's, after the skipped start
  // The same without the 3 s after each reset (the recovery, which ResetRecovery scores).
  std::vector<double> steady_abs_error_us;
  double bound_coverage = 0;          // share of scored samples with |error| <= the mapper's error bound
  std::uint64_t errors_returned = 0;  // samples the mapper refused to map
  std::uint64_t outliers = 0;
  std::uint64_t resets = 0;
  std::uint64_t beyond_slope_limit = 0;  // the mapper's count (ClockMapperStatistics)
  // One per reset in the stream's truth, or, where the stream has none, per reset the mapper detected.
  std::vector<ResetRecovery> recoveries;
};

hal::Result<StreamScore> score_stream(const ClockStream& stream, const timesync::ClockMapperConfig& config,
                                      double skip_s);

}  // namespace ravon::clock_eval
