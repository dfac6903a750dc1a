// The DSP's bus flooded with foreign traffic (issue 24): 8000 frames a second on other identifiers beside
// the encoder DSP's 100 samples a second, through the SLCAN driver on an emulated adapter (a pty) into the
// odometry's CanSource, read on a thread of its own as OdometryFeed reads it. Every DSP sample must arrive,
// and every foreign frame is counted. The CAN thread's share of a core is printed, not judged.
#include <gtest/gtest.h>
#include <time.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "drivers/can/dsp_protocol.hpp"
#include "drivers/can/slcan_bus.hpp"
#include "mocks/can/slcan_pty_adapter.hpp"
#include "odometry_input/can_source.hpp"

namespace ravon::odometry_input {
namespace {

using namespace std::chrono_literals;

constexpr int kSamples = 500;          // 5 s at 100 Hz
constexpr int kForeignPerSample = 80;  // 8000 a second
constexpr std::array<std::uint32_t, 5> kForeignIds{0x100, 0x183, 0x7FF, 0x18FF0001, 0x0CF00400};

hal::WheelSample dsp_sample(int i) {
  hal::WheelSample sample;
  sample.sequence = static_cast<std::uint32_t>(i);
  const auto ticks = static_cast<std::int64_t>(50 * i);
  sample.ticks = {ticks, ticks, ticks, ticks};
  sample.stamps.device = {.ticks = 10'000ULL * static_cast<std::uint64_t>(i) + 1,
                          .ticks_per_second = 1'000'000,
                          .counter_bits = 32};
  return sample;
}

hal::CanFrame foreign_frame(int n) {
  hal::CanFrame frame;
  frame.id = kForeignIds[static_cast<std::size_t>(n) % kForeignIds.size()];
  frame.extended = frame.id > 0x7FF;
  frame.length = 8;
  for (std::size_t i = 0; i < 8; ++i) frame.data[i] = static_cast<std::uint8_t>(n + static_cast<int>(i));
  return frame;
}

double thread_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

TEST(CanFlood, EveryDspSampleArrivesThroughSlcanAndEachForeignFrameIsCounted) {
  auto adapter = mocks::can::SlcanPtyAdapter::create(std::nullopt);
  ASSERT_TRUE(adapter) << adapter.error().message;
  auto bus = std::make_unique<drivers::can::SlcanBus>(drivers::can::SlcanConfig{(*adapter)->slave_path()});
  const drivers::can::SlcanBus& slcan = *bus;
  auto source = CanSource::create(std::move(bus), {}, {});
  ASSERT_TRUE(source) << source.error().message;

  std::atomic<bool> sent_all{false};
  int foreign_sent = 0;
  std::thread device([&] {
    auto next = std::chrono::steady_clock::now();
    for (int i = 0; i < kSamples; ++i) {
      for (const hal::CanFrame& frame : drivers::can::dsp::encode_sample(dsp_sample(i)))
        EXPECT_TRUE((*adapter)->send(frame));
      for (int k = 0; k < kForeignPerSample; ++k) {
        EXPECT_TRUE((*adapter)->send(foreign_frame(foreign_sent)));
        ++foreign_sent;
      }
      next += 10ms;
      std::this_thread::sleep_until(next);
    }
    (*adapter)->drain(5s);
    sent_all = true;
  });

  int delivered = 0;
  double cpu_s = 0;
  const auto start = std::chrono::steady_clock::now();
  std::thread can_thread([&] {
    const double cpu_start = thread_cpu_s();
    for (;;) {
      auto sample = (*source)->next(200ms);
      if (sample) {
        ++delivered;
      } else if (sample.error().code == hal::ErrorCode::kTimeout && sent_all) {
        break;
      }
    }
    cpu_s = thread_cpu_s() - cpu_start;
  });
  device.join();
  can_thread.join();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const auto& decoder = (*source)->decoder_statistics();
  std::printf(
      "%d DSP samples and %d foreign frames in %.1f s: decoded %llu samples, %llu foreign frames counted, "
      "%llu missed, %llu refused; CanSource delivered %d; the CAN thread used %.1f %% of a core\n",
      kSamples, foreign_sent, wall_s, static_cast<unsigned long long>(decoder.samples),
      static_cast<unsigned long long>(decoder.foreign_frames),
      static_cast<unsigned long long>(decoder.missed_samples),
      static_cast<unsigned long long>(decoder.rejected_total()), delivered, 100.0 * cpu_s / wall_s);
  EXPECT_EQ(decoder.samples, static_cast<std::uint64_t>(kSamples));
  EXPECT_EQ(decoder.missed_samples, 0u);
  EXPECT_EQ(decoder.rejected_total(), 0u);
  EXPECT_EQ(decoder.foreign_frames, static_cast<std::uint64_t>(foreign_sent));
  EXPECT_EQ(slcan.malformed_lines(), 0u);
  // The first samples teach the clock mapper; from then on each is an odometry sample.
  EXPECT_GE(delivered, kSamples - 1);
}

}  // namespace
}  // namespace ravon::odometry_input
