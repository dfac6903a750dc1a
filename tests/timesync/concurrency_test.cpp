// The odometry and head pose histories with one writer and two readers, and the pairer waiting on odometry
// written by another thread. Run under the TSan preset (label `threaded`).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <thread>

#include "time_units.hpp"
#include "timesync/frame_pairer.hpp"
#include "timesync/head_pose_history.hpp"
#include "timesync/odometry_history.hpp"

namespace ravon::timesync {
namespace {

using testing::kMs;

// Two readers look up times around the writer's position (some answers not yet, most poses, some evicted
// while being read) while the writer pushes kSamples samples. `check(t_ns)` looks one time up: nullopt for
// a non-answer, else whether what it read was whole.
struct RaceResult {
  std::uint64_t answers = 0;
  std::uint64_t bad = 0;
};

template <typename History, typename MakeSample, typename Check>
RaceResult race_writer_against_readers(History& history, MakeSample make_sample, Check check) {
  constexpr std::int64_t kSamples = 20'000;
  std::atomic<bool> writing{true};
  std::atomic<std::uint64_t> answers{0};
  std::atomic<std::uint64_t> bad{0};
  std::atomic<int> readers_started{0};
  auto reader = [&](std::uint64_t seed) {
    std::mt19937_64 random(seed);
    readers_started.fetch_add(1);
    while (writing.load(std::memory_order_acquire)) {
      const auto newest = static_cast<std::int64_t>(history.pushed());
      const std::int64_t t_ns =
          std::uniform_int_distribution<std::int64_t>((newest - 50) * kMs, (newest + 2) * kMs)(random);
      const std::optional<bool> whole = check(t_ns);
      if (!whole) continue;
      answers.fetch_add(1, std::memory_order_relaxed);
      if (!*whole) bad.fetch_add(1, std::memory_order_relaxed);
    }
  };
  std::thread first(reader, 1);
  std::thread second(reader, 2);
  while (readers_started.load() < 2) std::this_thread::yield();
  for (std::int64_t i = 0; i < kSamples; ++i) {
    EXPECT_TRUE(history.push(make_sample(i))) << i;
    // A real writer (a 100 Hz - 1 kHz device) is far slower than this loop; give the readers a chance too.
    if (i % 8 == 0) std::this_thread::yield();
  }
  writing.store(false, std::memory_order_release);
  first.join();
  second.join();
  EXPECT_EQ(history.pushed(), static_cast<std::uint64_t>(kSamples));
  return {answers.load(), bad.load()};
}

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
  const RaceResult result = race_writer_against_readers(history, line_sample, [&](std::int64_t t_ns) {
    const Lookup answer = history.lookup(hal::SystemTime{t_ns});
    if (answer.status != LookupStatus::kPose) return std::optional<bool>();
    const double x = static_cast<double>(t_ns) * 1e-9;
    const hal::OdometrySample& s = answer.sample;
    return std::optional<bool>(std::abs(s.pose.x - x) <= 1e-9 && std::abs(s.pose.y - 2 * x) <= 1e-9 &&
                               s.pose.yaw == 0 && std::abs(s.covariance[8] - 3 * x) <= 1e-9 &&
                               s.stamps.system->ns == t_ns);
  });
  EXPECT_EQ(result.bad, 0u);
  EXPECT_GT(result.answers, 0u);
}

// Every head sample lies on pan = x, tilt = -x / 2 with x = t in seconds: any torn or mixed read breaks that.
hal::HeadJointSample head_line_sample(std::int64_t index) {
  hal::HeadJointSample s;
  s.stamps.system = hal::SystemTime{index * kMs};
  s.sequence = static_cast<std::uint32_t>(index);
  const double x = static_cast<double>(index) * 1e-3;
  s.pan_rad = x;
  s.tilt_rad = -x / 2;
  return s;
}

TEST(HeadPoseHistoryConcurrency, ReadersSeeOnlyWholeSamplesWhileTheWriterRuns) {
  auto created = HeadPoseHistory::create({64, 5 * kMs});
  ASSERT_TRUE(created);
  HeadPoseHistory& history = **created;
  std::atomic<std::uint64_t> bad_last_before{0};
  const RaceResult result = race_writer_against_readers(history, head_line_sample, [&](std::int64_t t_ns) {
    if (const auto stored = history.last_before(hal::SystemTime{t_ns})) {
      const double stored_x = static_cast<double>(stored->sequence) * 1e-3;
      if (stored->stamps.system->ns > t_ns || stored->pan_rad != stored_x ||
          stored->tilt_rad != -stored_x / 2)
        bad_last_before.fetch_add(1, std::memory_order_relaxed);
    }
    const HeadLookup answer = history.lookup(hal::SystemTime{t_ns});
    if (answer.status != LookupStatus::kPose) return std::optional<bool>();
    const double x = static_cast<double>(t_ns) * 1e-9;
    const hal::HeadJointSample& s = answer.sample;
    return std::optional<bool>(std::abs(s.pan_rad - x) <= 1e-9 && std::abs(s.tilt_rad + x / 2) <= 1e-9 &&
                               s.stamps.system->ns == t_ns);
  });
  EXPECT_EQ(result.bad, 0u);
  EXPECT_EQ(bad_last_before.load(), 0u);
  EXPECT_GT(result.answers, 0u);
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
