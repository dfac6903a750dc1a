#pragma once
// Synthetic device clocks: skew, constant latency plus exponential jitter, and the variants of the bar
// (delayed outliers, a wrapping 32-bit microsecond counter, a device reset, a drifting skew). Most are of a
// camera's kind (30 Hz, 64-bit ns); wrap-32bit-us counts as the encoder DSP does, and pan-tilt is of the
// pan/tilt unit's kind (100 Hz, a free-running 32-bit us counter with its own skew).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "clock_stream.hpp"

namespace ravon::clock_eval {

enum class Variant { kConstantSkew, kOutliers, kWrap32, kReset, kDrift, kPanTilt };

std::vector<Variant> all_variants();
std::string to_string(Variant variant);

struct StreamShape {
  double rate_hz = 30;
  double duration_s = 60;
  double max_abs_skew_ppm = 100;   // each seed draws its skew uniformly in [-max, max]
  std::optional<double> skew_ppm;  // every seed's skew, instead of the draw
  double latency_s = 1e-3;
  double jitter_mean_s = 2e-3;
  double outlier_share = 0.01;
  double outlier_delay_s = 50e-3;
  double reset_at_s = 30;
  double drift_ppm = 20;  // change of skew over the whole stream
  double wrap_at_s = 25;  // the 32-bit microsecond counter wraps this far into the stream
  double pan_tilt_rate_hz = 100;
};

ClockStream make_stream(Variant variant, const StreamShape& shape, std::uint64_t seed);

}  // namespace ravon::clock_eval
