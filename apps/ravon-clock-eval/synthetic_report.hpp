#pragma once
// The synthetic mode's table: one row per variant over all seeds, judged against the bar of the timesync
// issue, with the reset variant's recovery on a line of its own.
#include <cstddef>

#include "synthetic_stream.hpp"
#include "timesync/clock_mapper.hpp"

namespace ravon::clock_eval {

struct Bar {
  double p99_constant_us = 50;
  double p99_drift_us = 100;
  std::size_t reset_samples_to_1ms = 10;
  double reset_seconds_to_100us = 3;
};

struct SyntheticRun {
  StreamShape shape;
  timesync::ClockMapperConfig config;
  int seeds = 10;
  double skip_s = 10;
};

void print_synthetic_header(const SyntheticRun& run);
// Prints the variant's row; returns whether every seed of it met the bar.
bool report_variant(Variant variant, const SyntheticRun& run, const Bar& bar);

}  // namespace ravon::clock_eval
