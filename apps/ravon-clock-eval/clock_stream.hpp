#pragma once
// A stream of clock samples with the truth beside each: what the eval feeds a mapper and scores it against.
#include <cstdint>
#include <string>
#include <vector>

#include "hal/time.hpp"

namespace ravon::clock_eval {

struct ClockSample {
  hal::DeviceTime device;
  hal::HostTime arrival;
  std::int64_t true_ns = 0;  // system time at which the device sampled
};

struct ClockStream {
  std::string name;
  std::vector<ClockSample> samples;
  std::vector<std::size_t> reset_indices;  // samples at which the device clock restarted
  // Whether reset_indices is the truth (synthetic streams). A CSV stream has no such truth: its recovery is
  // scored from the resets the mapper detects.
  bool reset_indices_are_truth = false;
};

}  // namespace ravon::clock_eval
