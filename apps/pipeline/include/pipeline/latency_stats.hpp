#pragma once
// Latency samples of one measurement (exposure to pose, one stage's work) and their percentiles. Samples
// are kept, not binned: a run has at most a few hundred thousand frames.
#include <cstdint>
#include <string>
#include <vector>

namespace ravon::pipeline {

struct LatencySummary {
  std::size_t count = 0;
  double p50_ms = 0;
  double p99_ms = 0;
  double max_ms = 0;
};

class LatencyStats {
 public:
  void reserve(std::size_t n) { samples_ns_.reserve(n); }
  void add(std::int64_t ns) { samples_ns_.push_back(ns); }
  std::size_t count() const { return samples_ns_.size(); }
  // Nearest-rank percentile, p in [0, 100]; 0 without samples.
  double percentile_ms(double p) const;
  LatencySummary summary() const;

 private:
  std::vector<std::int64_t> samples_ns_;
};

// "p50 12.3 ms, p99 45.6 ms (max 50.1 ms, 1234 samples)".
std::string format(const LatencySummary& summary);

}  // namespace ravon::pipeline
