#include "pipeline/latency_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ravon::pipeline {

double LatencyStats::percentile_ms(double p) const {
  if (samples_ns_.empty()) return 0;
  std::vector<std::int64_t> sorted = samples_ns_;
  const double rank = std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(sorted.size()));
  const std::size_t index = rank < 1 ? 0 : static_cast<std::size_t>(rank) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(index), sorted.end());
  return static_cast<double>(sorted[index]) * 1e-6;
}

LatencySummary LatencyStats::summary() const {
  LatencySummary s;
  s.count = samples_ns_.size();
  if (s.count == 0) return s;
  s.p50_ms = percentile_ms(50);
  s.p99_ms = percentile_ms(99);
  s.max_ms = static_cast<double>(*std::max_element(samples_ns_.begin(), samples_ns_.end())) * 1e-6;
  return s;
}

std::string format(const LatencySummary& s) {
  if (s.count == 0) return "no samples";
  char text[128];
  std::snprintf(text, sizeof text, "p50 %.1f ms, p99 %.1f ms (max %.1f ms, %zu samples)", s.p50_ms, s.p99_ms,
                s.max_ms, s.count);
  return text;
}

}  // namespace ravon::pipeline
