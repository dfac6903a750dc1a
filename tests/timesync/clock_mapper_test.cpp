#include "timesync/clock_mapper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "scripted_clock.hpp"

namespace ravon::timesync {
namespace {

using testing::ScriptedClock;
using testing::ScriptedSample;

constexpr std::int64_t kLatencyNs = 1'000'000;

ClockMapper make_mapper(std::int64_t latency_ns = kLatencyNs, const ClockStepSignal* signal = nullptr) {
  ClockMapperConfig config;
  config.transport_latency_ns = latency_ns;
  auto mapper = ClockMapper::create(config, signal);
  EXPECT_TRUE(mapper) << mapper.error().message;
  return std::move(*mapper);
}

MappedTime feed(ClockMapper& mapper, const ScriptedSample& s) {
  auto mapped = mapper.update(s.device, s.arrival);
  EXPECT_TRUE(mapped) << mapped.error().message;
  return mapped.value_or(MappedTime{});
}

std::int64_t error_ns(const MappedTime& mapped, const ScriptedSample& s) {
  return mapped.system.ns - s.true_ns;
}

TEST(ClockMapper, FollowsOffsetAndSkewOfAFastDevice) {
  ScriptedClock clock(+90.0, 1);
  ClockMapper mapper = make_mapper();
  std::int64_t worst_after_20s = 0;
  for (int i = 0; i < 30 * 40; ++i) {
    const ScriptedSample s = clock.next();
    const MappedTime m = feed(mapper, s);
    if (i >= 30 * 20) {
      worst_after_20s = std::max(worst_after_20s, std::abs(error_ns(m, s)));
      EXPECT_TRUE(m.ready);
      EXPECT_FALSE(m.has(MapFlag::kReset));
    }
  }
  // Naive arrival stamping would be off by the jitter (mean 2 ms); the mapper must be far inside that.
  EXPECT_LT(worst_after_20s, 200'000);
  EXPECT_EQ(mapper.statistics().resets, 0u);
  EXPECT_EQ(mapper.statistics().beyond_slope_limit, 0u);
}

// The skew limit is envelope.max_abs_slope (500 ppm by default): a device beyond it is counted, and maps
// well once the limit is raised above its skew.
TEST(ClockMapper, CountsSamplesBeyondTheSlopeLimitAndMapsWithinARaisedOne) {
  for (const double skew_ppm : {+600.0, -600.0}) {
    for (const double limit : {500e-6, 1000e-6}) {
      SCOPED_TRACE(::testing::Message() << "skew " << skew_ppm << " ppm, limit " << limit * 1e6 << " ppm");
      ClockMapperConfig config;
      config.transport_latency_ns = kLatencyNs;
      config.envelope.max_abs_slope = limit;
      auto mapper = ClockMapper::create(config);
      ASSERT_TRUE(mapper) << mapper.error().message;
      ScriptedClock clock(skew_ppm, 12);
      std::int64_t worst_after_20s = 0;
      for (int i = 0; i < 30 * 40; ++i) {
        const ScriptedSample s = clock.next();
        const MappedTime m = feed(*mapper, s);
        if (i >= 30 * 20) worst_after_20s = std::max(worst_after_20s, std::abs(error_ns(m, s)));
      }
      if (limit < std::abs(skew_ppm) * 1e-6) {
        EXPECT_GT(mapper->statistics().beyond_slope_limit, 30u * 20);
      } else {
        EXPECT_EQ(mapper->statistics().beyond_slope_limit, 0u);
        EXPECT_LT(worst_after_20s, 200'000);
      }
    }
  }
}

TEST(ClockMapper, IsNotReadyBeforeItHasLearnt) {
  ScriptedClock clock(-50.0, 2);
  ClockMapper mapper = make_mapper();
  const MappedTime first = feed(mapper, clock.next());
  EXPECT_TRUE(first.has(MapFlag::kFirstSample));
  EXPECT_FALSE(first.ready);
  EXPECT_FALSE(mapper.ready());
  for (int i = 0; i < 30 * 5; ++i) feed(mapper, clock.next());
  EXPECT_TRUE(mapper.ready());
}

TEST(ClockMapper, UnwrapsA32BitMicrosecondCounter) {
  ScriptedClock clock(+40.0, 3);
  clock.ticks_per_second = 1'000'000;
  clock.counter_bits = 32;
  clock.device_start_s = 4294.967296 - 20.0;  // wraps 20 s in
  ClockMapper mapper = make_mapper();
  std::int64_t worst_around_wrap = 0;
  bool wrapped = false;
  std::uint64_t last_ticks = 0;
  for (int i = 0; i < 30 * 30; ++i) {
    const ScriptedSample s = clock.next();
    wrapped = wrapped || s.device.ticks < last_ticks;
    last_ticks = s.device.ticks;
    const MappedTime m = feed(mapper, s);
    EXPECT_FALSE(m.has(MapFlag::kReset)) << "sample " << i;
    if (i > 30 * 15) worst_around_wrap = std::max(worst_around_wrap, std::abs(error_ns(m, s)));
  }
  ASSERT_TRUE(wrapped) << "the script must cross the wrap";
  EXPECT_LT(worst_around_wrap, 200'000);
}

TEST(ClockMapper, DetectsADeviceThatRebootedAndRecovers) {
  ScriptedClock clock(+70.0, 4);
  ClockMapper mapper = make_mapper();
  for (int i = 0; i < 30 * 20; ++i) feed(mapper, clock.next());
  clock.reboot(0.02);
  const ScriptedSample at_reset = clock.next();
  const MappedTime m = feed(mapper, at_reset);
  EXPECT_TRUE(m.has(MapFlag::kReset));
  EXPECT_EQ(m.epoch, 1u);
  EXPECT_EQ(mapper.statistics().resets, 1u);
  for (int i = 1; i < 10; ++i) feed(mapper, clock.next());
  for (int i = 0; i < 30 * 5; ++i) {
    const ScriptedSample s = clock.next();
    const MappedTime later = feed(mapper, s);
    EXPECT_LT(std::abs(error_ns(later, s)), 1'000'000) << "sample " << i << " after the first ten";
    EXPECT_FALSE(later.has(MapFlag::kReset));
  }
}

TEST(ClockMapper, DetectsADeviceClockThatJumpedFarAhead) {
  ScriptedClock clock(0.0, 5);
  ClockMapper mapper = make_mapper();
  for (int i = 0; i < 30 * 5; ++i) feed(mapper, clock.next());
  clock.jump(3600.0);
  EXPECT_TRUE(feed(mapper, clock.next()).has(MapFlag::kReset));
}

TEST(ClockMapper, RejectsADelayedArrivalAndStillMapsIt) {
  ScriptedClock clock(-30.0, 6);
  ClockMapper mapper = make_mapper();
  for (int i = 0; i < 30 * 20; ++i) feed(mapper, clock.next());
  const std::uint64_t outliers_before = mapper.statistics().outliers;
  const ScriptedSample late = clock.next(0.050);
  const MappedTime m = feed(mapper, late);
  EXPECT_TRUE(m.has(MapFlag::kOutlier));
  EXPECT_FALSE(m.has(MapFlag::kReset));
  EXPECT_LT(std::abs(error_ns(m, late)), 200'000);
  EXPECT_EQ(mapper.statistics().outliers, outliers_before + 1);
}

TEST(ClockMapper, ReinitialisesWhenTheDelayChangesForGood) {
  ScriptedClock clock(10.0, 7);
  ClockMapper mapper = make_mapper();
  for (int i = 0; i < 30 * 20; ++i) feed(mapper, clock.next());
  bool reset = false;
  for (int i = 0; i < 30 * 4 && !reset; ++i) reset = feed(mapper, clock.next(0.080)).has(MapFlag::kReset);
  EXPECT_TRUE(reset) << "an extra 80 ms for 4 s must end in a re-initialisation";
}

TEST(ClockMapper, SubtractsTheConfiguredLatencyWithoutEstimatingIt) {
  ScriptedClock clock_a(20.0, 8);
  ScriptedClock clock_b(20.0, 8);
  ClockMapper zero = make_mapper(0);
  ClockMapper calibrated = make_mapper(3'000'000);
  for (int i = 0; i < 300; ++i) {
    const MappedTime a = feed(zero, clock_a.next());
    const MappedTime b = feed(calibrated, clock_b.next());
    ASSERT_EQ(a.system.ns - b.system.ns, 3'000'000);
  }
}

TEST(ClockMapper, ReanchorsWhenTheSystemClockStepped) {
  ClockStepSignal signal;
  ScriptedClock clock(0.0, 9);
  ClockMapper mapper = make_mapper(kLatencyNs, &signal);
  for (int i = 0; i < 100; ++i) feed(mapper, clock.next());
  signal.raise();
  const MappedTime m = feed(mapper, clock.next());
  EXPECT_TRUE(m.has(MapFlag::kClockStep));
  EXPECT_EQ(mapper.statistics().clock_steps, 1u);
  EXPECT_FALSE(feed(mapper, clock.next()).has(MapFlag::kClockStep));
}

TEST(ClockMapper, MapsWithoutLearning) {
  ScriptedClock clock(15.0, 10);
  ClockMapper mapper = make_mapper();
  EXPECT_EQ(mapper.map(clock.next().device).error().code, hal::ErrorCode::kStopped);
  for (int i = 0; i < 600; ++i) feed(mapper, clock.next());
  const ScriptedSample s = clock.next();
  auto mapped = mapper.map(s.device);
  ASSERT_TRUE(mapped);
  EXPECT_LT(std::abs(error_ns(*mapped, s)), 200'000);
  EXPECT_EQ(mapper.statistics().samples, 600u);
}

TEST(ClockMapper, RefusesBadDeviceTimesAndConfigsByName) {
  ClockMapper mapper = make_mapper();
  auto bad = mapper.update(hal::DeviceTime{1, 0, 64}, hal::HostTime{1});
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_NE(bad.error().message.find("ticks_per_second"), std::string::npos);

  ASSERT_TRUE(mapper.update(hal::DeviceTime{1, 1'000'000, 32}, hal::HostTime{1}));
  auto changed = mapper.update(hal::DeviceTime{2, 1'000'000'000, 64}, hal::HostTime{2});
  ASSERT_FALSE(changed);
  EXPECT_NE(changed.error().message.find("one mapper serves one clock"), std::string::npos);

  ClockMapperConfig config;
  config.envelope.merge_ns = 0;
  auto refused = ClockMapper::create(config);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, hal::ErrorCode::kConfig);
  EXPECT_NE(refused.error().message.find("envelope.merge_ns"), std::string::npos);
}

TEST(ClockMapper, StampsWriteTheSystemTime) {
  ScriptedClock clock(0.0, 11);
  ClockMapper mapper = make_mapper();
  const ScriptedSample s = clock.next();
  hal::Stamps stamps{s.device, s.arrival, std::nullopt};
  auto mapped = mapper.stamp(stamps);
  ASSERT_TRUE(mapped);
  ASSERT_TRUE(stamps.system);
  EXPECT_EQ(stamps.system->ns, mapped->system.ns);
}

}  // namespace
}  // namespace ravon::timesync
