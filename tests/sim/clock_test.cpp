// Simulated clocks: camera stamps carry the configured offset, skew and arrival jitter; the DSP counter is a
// wrapping 32-bit microsecond clock.
#include <gtest/gtest.h>

#include <cmath>

#include "mocks/sim/world.hpp"
#include "sim_test_config.hpp"

namespace ravon::mocks::sim {
namespace {

TEST(SimClocks, CameraStampsFollowTheConfiguredClock) {
  SimConfig config = testing::small_config(31);
  config.camera_clock.offset_ns = 987'654'321'000;
  config.camera_clock.skew_ppm = -83;
  config.camera_clock.latency_ns = 6'000'000;
  config.camera_clock.jitter_mean_ns = 2'000'000;
  config.camera_clock.host_epoch_ns = 1'800'000'000'000'000'000;
  auto world = SimWorld::create(config);
  ASSERT_TRUE(world) << world.error().message;
  const SimWorld& w = **world;
  ASSERT_GT(w.frame_count(), 100u);
  // Least-squares line through (true time, device ticks): slope 1 + skew, intercept the offset.
  double st = 0, sd = 0, stt = 0, std_ = 0;
  const auto n = static_cast<double>(w.frame_count());
  for (std::size_t i = 0; i < w.frame_count(); ++i) {
    const double t = static_cast<double>(w.frame_true_ns(i));
    const double d = static_cast<double>(w.frame_stamps(i).device.ticks - 987'654'321'000ull);
    st += t;
    sd += d;
    stt += t * t;
    std_ += t * d;
  }
  const double slope = (n * std_ - st * sd) / (n * stt - st * st);
  const double intercept = (sd - slope * st) / n;
  EXPECT_NEAR((slope - 1.0) * 1e6, -83.0, 0.01);
  EXPECT_NEAR(intercept, 0.0, 2.0);
  EXPECT_EQ(w.frame_stamps(0).device.ticks_per_second, 1'000'000'000u);
  // Frames are periodic on the camera's own clock.
  EXPECT_EQ(w.frame_stamps(1).device.ticks - w.frame_stamps(0).device.ticks, 100'000'000u);
  double jitter_sum = 0;
  for (std::size_t i = 0; i < w.frame_count(); ++i) {
    const std::int64_t jitter =
        w.frame_stamps(i).host_arrival.ns - (1'800'000'000'000'000'000 + w.frame_true_ns(i) + 6'000'000);
    EXPECT_GE(jitter, 0) << "frame " << i;
    jitter_sum += static_cast<double>(jitter);
    if (i > 0) {
      EXPECT_GT(w.frame_stamps(i).host_arrival, w.frame_stamps(i - 1).host_arrival);
    }
  }
  EXPECT_NEAR(jitter_sum / n, 2'000'000.0, 500'000.0) << "mean exponential jitter";
}

TEST(SimClocks, WheelSamplesUseAWrappingMicrosecondCounter) {
  SimConfig config = testing::small_config(32);
  config.wheels.clock_offset_us = 4'294'900'000;  // wraps 67 ms into the drive
  config.wheels.clock_skew_ppm = 250;
  auto world = SimWorld::create(config);
  ASSERT_TRUE(world);
  const auto& samples = (*world)->wheels().samples();
  const auto& true_ns = (*world)->wheels().true_ns();
  ASSERT_GT(samples.size(), 1000u);
  bool wrapped = false;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_EQ(samples[i].stamps.device.ticks_per_second, 1'000'000u);
    EXPECT_EQ(samples[i].stamps.device.counter_bits, 32);
    EXPECT_LT(samples[i].stamps.device.ticks, 1ull << 32);
    const std::uint64_t step =
        (samples[i].stamps.device.ticks - samples[i - 1].stamps.device.ticks) & 0xFFFF'FFFFull;
    EXPECT_EQ(step, 10'000u);
    wrapped |= samples[i].stamps.device.ticks < samples[i - 1].stamps.device.ticks;
    EXPECT_EQ(samples[i].sequence, i);
  }
  EXPECT_TRUE(wrapped);
  // 10 ms on a clock 250 ppm fast is 9.9975 ms of true time.
  EXPECT_NEAR(static_cast<double>(true_ns.back() - true_ns.front()) / static_cast<double>(samples.size() - 1),
              1e7 / (1 + 250e-6), 1.0);
  const auto early = (*world)->wheels().up_to(1'000'000'000);
  ASSERT_FALSE(early.empty());
  EXPECT_LE(true_ns[early.size() - 1], 1'000'000'000);
  EXPECT_GT(true_ns[early.size()], 1'000'000'000);
}

}  // namespace
}  // namespace ravon::mocks::sim
