#include "pipeline/latency_stats.hpp"

#include <gtest/gtest.h>

namespace ravon::pipeline {
namespace {

// Within half a 1 % bin of the exact value.
void expect_within_a_bin(double measured, double exact) {
  EXPECT_NEAR(measured, exact, 0.005 * exact);
}

TEST(LatencyStats, NearestRankPercentilesOfMilliseconds) {
  LatencyStats stats;
  for (int i = 100; i >= 1; --i) stats.add(static_cast<std::int64_t>(i) * 1'000'000);
  const LatencySummary s = stats.summary();
  EXPECT_EQ(s.count, 100u);
  expect_within_a_bin(s.p50_ms, 50.0);
  expect_within_a_bin(s.p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(s.max_ms, 100.0);
  EXPECT_DOUBLE_EQ(stats.percentile_ms(0), 1.0) << "the smallest sample is exact";
  EXPECT_DOUBLE_EQ(stats.percentile_ms(100), 100.0) << "the largest sample is exact";
}

TEST(LatencyStats, OneOutlierShowsInP99NotInP50) {
  LatencyStats stats;
  for (int i = 0; i < 99; ++i) stats.add(10'000'000);
  stats.add(500'000'000);
  expect_within_a_bin(stats.summary().p50_ms, 10.0);
  expect_within_a_bin(stats.summary().p99_ms, 10.0);
  EXPECT_DOUBLE_EQ(stats.summary().max_ms, 500.0);
  stats.add(500'000'000);
  expect_within_a_bin(stats.summary().p99_ms, 500.0);
}

TEST(LatencyStats, SubMicrosecondAndHugeSamplesStayInRange) {
  LatencyStats stats;
  stats.add(10);
  stats.add(3'600'000'000'000);  // an hour: beyond the last bin's start
  stats.add(20);
  stats.add(3'600'000'000'000);
  EXPECT_DOUBLE_EQ(stats.percentile_ms(0), 10e-6);
  EXPECT_LE(stats.percentile_ms(50), 1e-3) << "20 ns is in the first bin, up to 1 us";
  EXPECT_DOUBLE_EQ(stats.summary().max_ms, 3'600'000.0);
  EXPECT_GT(stats.percentile_ms(75), 1'000'000.0) << "an hour is in the last bin, from about 20 min";
  EXPECT_LE(stats.percentile_ms(75), 3'600'000.0);
}

TEST(LatencyStats, EmptyHasNoSamples) {
  const LatencyStats stats;
  EXPECT_EQ(stats.summary().count, 0u);
  EXPECT_EQ(format(stats.summary()), "no samples");
}

}  // namespace
}  // namespace ravon::pipeline
