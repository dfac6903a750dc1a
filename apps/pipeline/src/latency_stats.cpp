#include "pipeline/latency_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ravon::pipeline {
namespace {

constexpr double kFloorNs = 1000;  // bin 0 holds everything up to 1 us
constexpr double kRatio = 1.01;    // bin b >= 1 holds [floor r^(b-1), floor r^b)

}  // namespace

void LatencyStats::add(std::int64_t ns) {
  std::size_t bin = 0;
  if (static_cast<double>(ns) > kFloorNs) {
    const double position = std::log(static_cast<double>(ns) / kFloorNs) / std::log(kRatio);
    bin = std::min(kBins - 1, static_cast<std::size_t>(position) + 1);
  }
  ++bins_[bin];
  ++count_;
  min_ns_ = std::min(min_ns_, ns);
  max_ns_ = std::max(max_ns_, ns);
}

double LatencyStats::percentile_ms(double p) const {
  if (count_ == 0) return 0;
  const double rank = std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(count_));
  const std::uint64_t wanted = rank < 1 ? 1 : static_cast<std::uint64_t>(rank);
  if (wanted == 1) return static_cast<double>(min_ns_) * 1e-6;  // the ends are kept exactly
  if (wanted >= count_) return static_cast<double>(max_ns_) * 1e-6;
  std::uint64_t seen = 0;
  std::size_t bin = 0;
  while (bin + 1 < kBins && seen + bins_[bin] < wanted) seen += bins_[bin++];
  // The bin's geometric middle, never outside what was seen.
  const double middle = bin == 0 ? kFloorNs / 2 : kFloorNs * std::pow(kRatio, static_cast<double>(bin) - 0.5);
  return std::clamp(middle, static_cast<double>(min_ns_), static_cast<double>(max_ns_)) * 1e-6;
}

LatencySummary LatencyStats::summary() const {
  LatencySummary s;
  s.count = count_;
  if (s.count == 0) return s;
  s.p50_ms = percentile_ms(50);
  s.p99_ms = percentile_ms(99);
  s.max_ms = static_cast<double>(max_ns_) * 1e-6;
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
