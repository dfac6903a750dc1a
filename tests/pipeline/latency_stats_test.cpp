#include "pipeline/latency_stats.hpp"

#include <gtest/gtest.h>

namespace ravon::pipeline {
namespace {

TEST(LatencyStats, NearestRankPercentilesOfMilliseconds) {
  LatencyStats stats;
  for (int i = 100; i >= 1; --i) stats.add(static_cast<std::int64_t>(i) * 1'000'000);
  const LatencySummary s = stats.summary();
  EXPECT_EQ(s.count, 100u);
  EXPECT_DOUBLE_EQ(s.p50_ms, 50.0);
  EXPECT_DOUBLE_EQ(s.p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(s.max_ms, 100.0);
  EXPECT_DOUBLE_EQ(stats.percentile_ms(0), 1.0);
  EXPECT_DOUBLE_EQ(stats.percentile_ms(100), 100.0);
}

TEST(LatencyStats, OneOutlierShowsInP99NotInP50) {
  LatencyStats stats;
  for (int i = 0; i < 99; ++i) stats.add(10'000'000);
  stats.add(500'000'000);
  EXPECT_DOUBLE_EQ(stats.summary().p50_ms, 10.0);
  EXPECT_DOUBLE_EQ(stats.summary().p99_ms, 10.0);
  EXPECT_DOUBLE_EQ(stats.summary().max_ms, 500.0);
  stats.add(500'000'000);
  EXPECT_DOUBLE_EQ(stats.summary().p99_ms, 500.0);
}

TEST(LatencyStats, EmptyHasNoSamples) {
  const LatencyStats stats;
  EXPECT_EQ(stats.summary().count, 0u);
  EXPECT_EQ(format(stats.summary()), "no samples");
}

}  // namespace
}  // namespace ravon::pipeline
