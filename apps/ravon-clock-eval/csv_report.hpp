#pragma once
// The CSV mode's table: one row per file with the mapper's error, naive stamping's, and the counts the
// synthetic mode prints (unmapped samples, outliers, resets, samples beyond the slope limit), then a line on
// the recovery from the resets the mapper detected and a warning when the skew lay beyond the slope limit.
#include <string>

#include "csv_stream.hpp"
#include "hal/result.hpp"
#include "timesync/clock_mapper.hpp"

namespace ravon::clock_eval {

void print_csv_header();
hal::Status report_csv_stream(const std::string& path, const CsvClock& clock,
                              const timesync::ClockMapperConfig& config, double skip_s);

}  // namespace ravon::clock_eval
