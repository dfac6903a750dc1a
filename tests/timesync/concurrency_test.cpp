// The odometry history with one writer and two readers, and the pairer waiting on odometry written by
// another thread. Run under the TSan preset (label `threaded`).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <random>
#include <thread>

#include "time_units.hpp"
#include "timesync/frame_pairer.hpp"
#include "timesync/odometry_history.hpp"

namespace ravon::timesync {
namespace {

using testing::kMs;

// Every sample lies on the line y = 2x with x = t in seconds: any torn or mixed read breaks that.
hal::OdometrySample line_sample(std::int64_t index) {
  hal::OdometrySample s;
  s.stamps.system = hal::SystemTime{index * kMs};
  const double x = static_cast<double>(index) * 1e-3;
  s.pose = {x, 2 * x, 0};
  s.covariance = {x, 0, 0, 0, 2 * x, 0, 0, 0, 3 * x};
  return s;
}

TEST(OdometryHistoryConcurrency, ReadersSeeOnlyWholeSamplesWhileTheWriterRuns) {
  auto created = OdometryHistory::create({64, 5 * kMs});
  ASSERT_TRUE(created);
  OdometryHistory& history = **created;
  constexpr std::int64_t kSamples = 20'000;
  std::atomic<bool> writing{true};
  std::atomic<std::uint64_t> poses{0};
  std::atomic<std::uint64_t> bad{0};
  std::atomic<int> readers_started{0};

  auto reader = [&](std::uint64_t seed) {
    std::mt19937_64 random(seed);
    readers_started.fetch_add(1);
    while (writing.load(std::memory_order_acquire)) {
      // Around the writer's position: some answers not yet, most poses, some evicted while being read.
      const auto newest = static_cast<std::int64_t>(history.pushed());
      const std::int64_t t_ns =
          std::uniform_int_distribution<std::int64_t>((newest - 50) * kMs, (newest + 2) * kMs)(random);
      const Lookup answer = history.lookup(hal::SystemTime{t_ns});
      if (answer.status != LookupStatus::kPose) continue;
      poses.fetch_add(1, std::memory_order_relaxed);
      const double x = static_cast<double>(t_ns) * 1e-9;
      const hal::OdometrySample& s = answer.sample;
      if (std::abs(s.pose.x - x) > 1e-9 || std::abs(s.pose.y - 2 * x) > 1e-9 || s.pose.yaw != 0 ||
          std::abs(s.covariance[8] - 3 * x) > 1e-9 || s.stamps.system->ns != t_ns) {
        bad.fetch_add(1, std::memory_order_relaxed);
      }
    }
  };
  std::thread first(reader, 1);
  std::thread second(reader, 2);
  while (readers_started.load() < 2) std::this_thread::yield();
  for (std::int64_t i = 0; i < kSamples; ++i) {
    ASSERT_TRUE(history.push(line_sample(i)));
    // A real writer (a 100 Hz - 1 kHz DSP) is far slower than this loop; give the readers a chance too.
    if (i % 8 == 0) std::this_thread::yield();
  }
  writing.store(false, std::memory_order_release);
  first.join();
  second.join();
  EXPECT_EQ(bad.load(), 0u);
  EXPECT_GT(poses.load(), 0u);
  EXPECT_EQ(history.pushed(), static_cast<std::uint64_t>(kSamples));
}

TEST(FramePairerConcurrency, WaitPairsOdometryThatAnotherThreadDeliversLate) {
  auto created = OdometryHistory::create({256, 50 * kMs});
  ASSERT_TRUE(created);
  OdometryHistory& history = **created;
  const std::int64_t start = system_now().ns;
  auto shifted = [start](std::int64_t index) {
    hal::OdometrySample s = line_sample(index);
    s.stamps.system->ns += start;
    return s;
  };
  ASSERT_TRUE(history.push(shifted(0)));
  // The frame is 5 ms ahead of the newest odometry; the writer delivers the samples after it 20 ms later.
  FramePairer pairer(history, FramePairerConfig{2'000 * kMs, kMs});
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (std::int64_t i = 1; i <= 20; ++i) ASSERT_TRUE(history.push(shifted(i)));
  });
  const PairingResult result = pairer.wait(hal::SystemTime{start + 5 * kMs});
  writer.join();
  ASSERT_EQ(result.status, PairingStatus::kPaired);
  EXPECT_TRUE(result.has(PairingFlag::kLate));
  EXPECT_NEAR(result.delta.current.x, 5e-3, 1e-9);
}

}  // namespace
}  // namespace ravon::timesync
