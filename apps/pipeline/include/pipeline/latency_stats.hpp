#pragma once
// Latency samples of one measurement (exposure to pose, one stage's work) and their percentiles, in a fixed
// histogram of logarithmic bins 1 % wide from 1 us to about 20 minutes: memory stays the same however
// long the run, and a percentile is within half a bin (0.5 %) of the exact nearest-rank value.
#include <array>
#include <cstdint>
#include <limits>
#include <string>

namespace ravon::pipeline {

struct LatencySummary {
  std::size_t count = 0;
  double p50_ms = 0;
  double p99_ms = 0;
  double max_ms = 0;
};

class LatencyStats {
 public:
  void add(std::int64_t ns);
  std::size_t count() const { return count_; }
  // Nearest-rank percentile, p in [0, 100]; 0 without samples.
  double percentile_ms(double p) const;
  LatencySummary summary() const;

 private:
  static constexpr std::size_t kBins = 2100;
  std::array<std::uint64_t, kBins> bins_{};
  std::size_t count_ = 0;
  std::int64_t min_ns_ = std::numeric_limits<std::int64_t>::max();
  std::int64_t max_ns_ = std::numeric_limits<std::int64_t>::min();
};

// "p50 12.3 ms, p99 45.6 ms (max 50.1 ms, 1234 samples)".
std::string format(const LatencySummary& summary);

}  // namespace ravon::pipeline
