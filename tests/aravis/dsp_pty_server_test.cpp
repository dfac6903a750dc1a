// ravon-fake-stereo's simulated encoder DSP: one cycle of the world's samples, repeated so that the DSP's
// clock, ticks and sequence go on across the cycles as the cameras' stamps do, and served on an SLCAN pty
// in step with the wall clock the fake cameras pick their frames by.
#include "fake_stereo/dsp_pty_server.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <thread>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/slcan_bus.hpp"
#include "fake_stereo/dsp_timeline.hpp"
#include "mocks/sim/world.hpp"

namespace ravon::fake_stereo {
namespace {

constexpr std::size_t kFrames = 40;  // 4 s of track20 at 10 Hz

const DspTimeline& track20_timeline() {
  static const DspTimeline timeline = [] {
    SourceOptions options;
    options.kind = "sim";
    auto made = sim_dsp_timeline(options, kFrames);
    EXPECT_TRUE(made) << made.error().message;
    return made ? *made : DspTimeline{};
  }();
  return timeline;
}

TEST(DspTimeline, HoldsOneCycleOfTheWorldsSamplesAfterTheFirstFrame) {
  const DspTimeline& timeline = track20_timeline();
  ASSERT_FALSE(timeline.samples.empty());
  EXPECT_EQ(timeline.cycle_ns, timeline.frame_period_ns * static_cast<std::int64_t>(kFrames));
  EXPECT_NEAR(static_cast<double>(timeline.frame_period_ns), 1e8, 1e5);
  // The world's DSP samples at 100 Hz.
  EXPECT_NEAR(static_cast<double>(timeline.samples.size()), 400.0, 2.0);

  for (std::size_t i = 0; i < timeline.offset_ns.size(); ++i) {
    EXPECT_GE(timeline.offset_ns[i], 0);
    EXPECT_LT(timeline.offset_ns[i], timeline.cycle_ns);
    if (i > 0) {
      EXPECT_GT(timeline.offset_ns[i], timeline.offset_ns[i - 1]);
    }
  }
}

TEST(DspTimeline, TheDrivesLastFramesHaveSamplesUpToTheEndOfTheCycle) {
  auto world = mocks::sim::SimWorld::create(mocks::sim::SimConfig{});
  ASSERT_TRUE(world) << world.error().message;
  SourceOptions options;
  options.kind = "sim";
  options.first_frame = (*world)->frame_count() - kFrames;
  auto timeline = sim_dsp_timeline(options, kFrames);
  ASSERT_TRUE(timeline) << timeline.error().message;
  // The drive ends with its last frame; the cycle a frame period later. The DSP must not fall silent there.
  const std::int64_t sample_period = timeline->cycle_ns / 400;
  EXPECT_GE(timeline->offset_ns.back(), timeline->cycle_ns - 2 * sample_period);
  for (std::size_t i = 1; i < timeline->offset_ns.size(); ++i) {
    EXPECT_LT(timeline->offset_ns[i] - timeline->offset_ns[i - 1], 2 * sample_period) << "a hole at " << i;
  }
  drivers::can::DspDecoder decoder;
  for (std::size_t i = 0; i < timeline->samples.size(); ++i) {
    for (const hal::CanFrame& frame : drivers::can::dsp::encode_sample(timeline->repeated(i, 0))) {
      EXPECT_FALSE(decoder.push(frame).rejection) << "sample " << i;
    }
  }
  EXPECT_EQ(decoder.statistics().missed_samples, 0u);
}

TEST(DspTimeline, ARepeatedCycleGoesOnWhereTheLastOneEndedForTheDecoder) {
  const DspTimeline& timeline = track20_timeline();
  ASSERT_GT(timeline.samples.size(), 20u);
  drivers::can::DspDecoder decoder;
  std::size_t samples = 0;
  const std::size_t n = timeline.samples.size();
  // The end of cycle 7 and the start of cycle 8, as the server sends them.
  for (std::size_t k = n - 10; k < n + 10; ++k) {
    const std::int64_t cycle = 7 + static_cast<std::int64_t>(k / n);
    for (const hal::CanFrame& frame : drivers::can::dsp::encode_sample(timeline.repeated(k % n, cycle))) {
      const drivers::can::DspDecodeResult result = decoder.push(frame);
      EXPECT_FALSE(result.rejection) << "sample " << k << ": "
                                     << drivers::can::dsp::to_string(*result.rejection);
      if (result.sample) ++samples;
    }
  }
  EXPECT_EQ(samples, 20u);
  EXPECT_EQ(decoder.statistics().missed_samples, 0u);
  EXPECT_EQ(decoder.statistics().resyncs, 0u);
  EXPECT_EQ(decoder.statistics().restarts, 0u);
  // Across the repetition the ticks and the DSP clock advance by about one sample's step.
  const hal::WheelSample last = timeline.repeated(n - 1, 7), first = timeline.repeated(0, 8);
  const hal::WheelSample before = timeline.repeated(n - 2, 7);
  for (std::size_t wheel = 0; wheel < 4; ++wheel) {
    const std::int64_t step = last.ticks[wheel] - before.ticks[wheel];
    EXPECT_NEAR(static_cast<double>(first.ticks[wheel] - last.ticks[wheel]), static_cast<double>(step),
                std::max<double>(3.0, 0.5 * static_cast<double>(step)));
  }
  // The clock within a tenth of a step: the cycle is the cameras' length, which the DSP's skew stretches.
  const std::uint64_t mask = (std::uint64_t{1} << last.stamps.device.counter_bits) - 1;
  const auto clock_step = static_cast<double>((last.stamps.device.ticks - before.stamps.device.ticks) & mask);
  EXPECT_NEAR(static_cast<double>((first.stamps.device.ticks - last.stamps.device.ticks) & mask), clock_step,
              0.1 * clock_step);
}

TEST(DspPtyServer, SendsTheSamplesOnTheSlcanPtyInStepWithTheCameraCycle) {
  const DspTimeline& timeline = track20_timeline();
  ASSERT_FALSE(timeline.samples.empty());
  const std::filesystem::path link =
      std::filesystem::temp_directory_path() / ("ravon_dsp_pty_" + std::to_string(getpid()));
  auto adapter = mocks::can::SlcanPtyAdapter::create(link);
  ASSERT_TRUE(adapter) << adapter.error().message;
  std::shared_ptr<mocks::can::SlcanPtyAdapter> shared_adapter = std::move(*adapter);
  auto server = DspPtyServer::start(timeline, timeline.frame_period_ns, shared_adapter);
  ASSERT_TRUE(server) << server.error().message;
  // Nothing goes out before a host opens the channel; what fell due meanwhile is counted, not queued.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  drivers::can::SlcanBus bus(drivers::can::SlcanConfig{link.string()});
  ASSERT_TRUE(bus.start());
  EXPECT_GT((*server)->statistics().channel_closed, 0u);

  drivers::can::DspDecoder decoder;
  std::vector<hal::WheelSample> received;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(600);
  while (std::chrono::steady_clock::now() < until) {
    auto frame = bus.receive(std::chrono::milliseconds(100));
    if (!frame) continue;
    const drivers::can::DspDecodeResult result = decoder.push(*frame);
    EXPECT_FALSE(result.rejection);
    if (result.sample) received.push_back(*result.sample);
  }
  bus.stop();
  ASSERT_GE(received.size(), 30u) << "100 Hz for 0.6 s";
  // Each sample arrives when its offset in the cycle comes round on the wall clock. It is known by its DSP
  // time, which each repetition of the cycle continues.
  const std::size_t n = timeline.samples.size();
  for (const hal::WheelSample& sample : received) {
    const std::int64_t arrival = sample.stamps.host_arrival.ns;
    std::optional<std::int64_t> due;
    for (std::int64_t cycle = arrival / timeline.cycle_ns - 1; cycle <= arrival / timeline.cycle_ns;
         ++cycle) {
      for (std::size_t i = 0; i < n; ++i) {
        if (timeline.repeated(i, cycle).stamps.device.ticks == sample.stamps.device.ticks)
          due = cycle * timeline.cycle_ns + timeline.offset_ns[i];
      }
    }
    ASSERT_TRUE(due) << "a sample whose DSP time " << sample.stamps.device.ticks
                     << " the cycle does not hold";
    EXPECT_GE(arrival - *due, -1'000'000) << "a sample came before it was due";
    EXPECT_LT(arrival - *due, 50'000'000) << "a sample is out of step with the cycle";
  }
  EXPECT_GE((*server)->statistics().sent, received.size() * 3);
  EXPECT_EQ((*server)->statistics().refused, 0u);
  server->reset();
  shared_adapter.reset();
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(link))) << "the link is removed";
}

}  // namespace
}  // namespace ravon::fake_stereo
