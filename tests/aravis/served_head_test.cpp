// ravon-fake-stereo's pan/tilt unit: the simulated unit's samples in step with the served cycle of images
// until the host commands it, then moving as commanded and acknowledging each command; and the same on the
// SLCAN pty it shares with the encoder DSP.
#include "fake_stereo/served_head.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "drivers/can/frame_fields.hpp"
#include "drivers/can/ptu_decoder.hpp"
#include "drivers/can/slcan_bus.hpp"
#include "fake_stereo/head_pty_server.hpp"

namespace ravon::fake_stereo {
namespace {

namespace ptu = drivers::can::ptu;
using mocks::sim::kRadPerDeg;

constexpr std::int64_t kFirstNs = 5'000'000'000;
constexpr std::int64_t kCycleNs = 2'000'000'000;
constexpr double kToleranceRad = 0.03 * kRadPerDeg;  // quantisation and noise

mocks::sim::HeadConfig sinusoid() {
  mocks::sim::HeadConfig config;
  config.profile = mocks::sim::HeadProfile::kSinusoid;
  config.pan_frequency_hz = 0.5;
  config.tilt_amplitude_rad = 10 * kRadPerDeg;
  return config;
}

// Feeds the frames of samples [from, to) to the decoder and hands each decoded sample to `check`.
template <typename Check>
void serve(ServedHead& head, drivers::can::PtuDecoder& decoder, std::uint64_t from, std::uint64_t to,
           Check check) {
  for (std::uint64_t index = from; index < to; ++index) {
    const auto frames = head.sample(index);
    for (const hal::CanFrame& frame : frames) {
      const drivers::can::PtuDecodeResult result = decoder.push(frame);
      ASSERT_FALSE(result.rejection) << "sample " << index << ": " << ptu::to_string(*result.rejection);
      if (result.sample) check(index, *result.sample, *ptu::decode_time_stamp(frames[1]));
    }
  }
}

hal::CanFrame command(ptu::CommandMode mode, double pan, double tilt, std::uint8_t counter) {
  return ptu::encode(ptu::CommandFrame{
      .mode = mode, .pan = ptu::degrees_to_raw(pan), .tilt = ptu::degrees_to_raw(tilt), .counter = counter});
}

TEST(ServedHead, ShowsTheScriptedProfileOfTheServedImagesCycleAfterCycle) {
  const mocks::sim::HeadConfig config = sinusoid();
  ServedHead head(3, config, kFirstNs, kCycleNs);
  const mocks::sim::HeadMotion world(3, config);
  drivers::can::PtuDecoder decoder;
  const std::uint64_t first = head.first_index_at(kCycleNs / 2);
  EXPECT_GE(head.due_ns(first), kCycleNs / 2);
  EXPECT_LT(head.due_ns(first - 1), kCycleNs / 2);
  // Within one cycle: the world's head at the time of the image served then.
  serve(head, decoder, first, first + 50, [&](std::uint64_t index, const hal::HeadJointSample& sample, auto) {
    const mocks::sim::JointAngles truth = world.at(kFirstNs + head.due_ns(index));
    EXPECT_NEAR(sample.pan_rad, truth.pan_rad, kToleranceRad) << index;
    EXPECT_NEAR(sample.tilt_rad, truth.tilt_rad, kToleranceRad) << index;
  });
  // Three cycles on, the same angles at the same place in the cycle; the unit's clock went on.
  drivers::can::PtuDecoder later;
  const std::uint64_t again = head.first_index_at(3 * kCycleNs + kCycleNs / 2 + 100'000'000);
  serve(head, later, again, again + 20, [&](std::uint64_t index, const hal::HeadJointSample& sample, auto) {
    const mocks::sim::JointAngles truth = world.at(kFirstNs + head.due_ns(index) % kCycleNs);
    EXPECT_NEAR(sample.pan_rad, truth.pan_rad, kToleranceRad) << index;
  });
  EXPECT_EQ(decoder.statistics().last_command_result, ptu::CommandResult::kNoCommandYet);
}

TEST(ServedHead, AFixedHeadIsOneUnbrokenStreamAcrossTheCycles) {
  ServedHead head(1, mocks::sim::HeadConfig{}, kFirstNs, kCycleNs);
  drivers::can::PtuDecoder decoder;
  const std::uint64_t first = head.first_index_at(kCycleNs - 300'000'000);
  serve(head, decoder, first, first + 100, [](std::uint64_t, const hal::HeadJointSample& sample, auto) {
    EXPECT_NEAR(sample.pan_rad, 0, kToleranceRad);
    EXPECT_EQ(sample.status, 0);
  });
  EXPECT_EQ(decoder.statistics().samples, 100U);
  EXPECT_EQ(decoder.statistics().missed_samples, 0U);
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
}

TEST(ServedHead, APositionCommandIsAcknowledgedAndMovesTheHeadOnFromWhereItWas) {
  const mocks::sim::HeadConfig config = sinusoid();
  ServedHead head(3, config, kFirstNs, kCycleNs);
  const mocks::sim::HeadMotion world(3, config);
  drivers::can::PtuDecoder decoder;
  const std::uint64_t first = head.first_index_at(kCycleNs - 200'000'000);
  serve(head, decoder, first, first + 10, [](auto...) {});
  const std::uint64_t at = first + 10;
  head.on_host_frame(command(ptu::CommandMode::kPosition, 20, -5, 7), at);
  EXPECT_EQ(head.command_counter(), 7);
  EXPECT_EQ(head.command_result(), ptu::CommandResult::kAccepted);
  // The command takes effect at the sample it was taken at: that sample still shows the scripted profile,
  // and the head goes on from there without a jump, across the cycle's end too (the decoder refuses none).
  const mocks::sim::JointAngles start = world.at(kFirstNs + head.due_ns(at) % kCycleNs);
  double last_pan = start.pan_rad;
  serve(head, decoder, at, at + 150,
        [&](std::uint64_t index, const hal::HeadJointSample& sample, const ptu::TimeStampFrame& stamp) {
          EXPECT_EQ(stamp.command_counter, 7);
          EXPECT_EQ(stamp.command_result, ptu::CommandResult::kAccepted);
          if (index == at) {
            EXPECT_NEAR(sample.pan_rad, start.pan_rad, kToleranceRad);
          }
          EXPECT_LE(std::abs(sample.pan_rad - last_pan), config.max_rate_rad_s * 0.0101 + kToleranceRad);
          last_pan = sample.pan_rad;
        });
  EXPECT_NEAR(last_pan, 20 * kRadPerDeg, kToleranceRad) << "reached at 60 deg/s within 1.5 s";
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
}

TEST(ServedHead, RefusesTargetsBeyondTheLimitsAndRatesTooHighAndSaysSo) {
  ServedHead head(1, mocks::sim::HeadConfig{}, kFirstNs, kCycleNs);
  drivers::can::PtuDecoder decoder;
  head.on_host_frame(command(ptu::CommandMode::kPosition, 50, 0, 1), 10);
  EXPECT_EQ(head.command_result(), ptu::CommandResult::kBeyondJointLimits);
  head.on_host_frame(command(ptu::CommandMode::kVelocity, 0, 90, 2), 10);
  EXPECT_EQ(head.command_result(), ptu::CommandResult::kRateTooHigh);
  serve(head, decoder, 10, 60, [](std::uint64_t, const hal::HeadJointSample& sample, const auto& stamp) {
    EXPECT_EQ(stamp.command_counter, 2);
    EXPECT_EQ(stamp.command_result, ptu::CommandResult::kRateTooHigh);
    EXPECT_NEAR(sample.pan_rad, 0, kToleranceRad) << "a refused command moves nothing";
  });
  // A velocity within the rate turns the joint at it.
  head.on_host_frame(command(ptu::CommandMode::kVelocity, 10, 0, 3), 60);
  EXPECT_EQ(head.command_result(), ptu::CommandResult::kAccepted);
  double pan = 0;
  serve(head, decoder, 60, 161,
        [&](std::uint64_t, const hal::HeadJointSample& sample, auto) { pan = sample.pan_rad; });
  EXPECT_NEAR(pan, 10 * kRadPerDeg, 0.05 * kRadPerDeg) << "1 s at 10 deg/s";
  // Taken at sample 161, a stop holds the joint where it was then, a step on from sample 160.
  head.on_host_frame(command(ptu::CommandMode::kStop, 0, 0, 4), 161);
  serve(head, decoder, 161, 200, [&](std::uint64_t, const hal::HeadJointSample& sample, auto) {
    EXPECT_NEAR(sample.pan_rad, pan + 0.1 * kRadPerDeg, kToleranceRad) << "stopped where it was";
  });
  EXPECT_EQ(head.statistics().commands, 4U);
}

TEST(ServedHead, AnswersAnUnknownModeAndIgnoresABrokenFrame) {
  ServedHead head(1, mocks::sim::HeadConfig{}, kFirstNs, kCycleNs);
  hal::CanFrame unknown = command(ptu::CommandMode::kStop, 0, 0, 9);
  unknown.data[0] = 7;  // the mode byte, then sealed again
  drivers::can::seal(unknown, 9);
  head.on_host_frame(unknown, 0);
  EXPECT_EQ(head.command_counter(), 9);
  EXPECT_EQ(head.command_result(), ptu::CommandResult::kUnknownMode);
  hal::CanFrame broken = command(ptu::CommandMode::kPosition, 10, 0, 10);
  broken.data[7] ^= 1;
  head.on_host_frame(broken, 0);
  hal::CanFrame foreign = broken;
  foreign.id = 0x180;
  head.on_host_frame(foreign, 0);
  EXPECT_EQ(head.command_counter(), 9) << "a frame that fails its checks is not answered";
  EXPECT_EQ(head.statistics().commands, 1U);
  EXPECT_EQ(head.statistics().refused_frames, 1U);
  EXPECT_EQ(head.statistics().foreign_frames, 1U);
}

// The servers place themselves by dividing the wall clock by the cycle: it must be the cameras' repetition to
// the nanosecond, even where the source's cycle is no whole number of its (rounded) frame periods.
TEST(WallCycle, IsExactlyTheCamerasRepetitionAndMapsTheSourcesCycleOntoIt) {
  const WallCycle cycle = WallCycle::of(155 * 100'004'000LL + 3, 100'004'000, 100'000'000);
  EXPECT_EQ(cycle.cycle_wall_ns, 155 * 100'000'000LL);
  EXPECT_EQ(cycle.wall_offset(155 * 100'004'000LL + 3), cycle.cycle_wall_ns);
  EXPECT_NEAR(static_cast<double>(cycle.wall_offset(100'004'000)), 100'000'000, 1);
}

TEST(HeadPtyServer, ServesTheUnitOnTheSlcanPtyAndTakesTheHostsCommands) {
  const std::filesystem::path link =
      std::filesystem::temp_directory_path() / ("ravon_head_pty_" + std::to_string(getpid()));
  auto adapter = mocks::can::SlcanPtyAdapter::create(link);
  ASSERT_TRUE(adapter) << adapter.error().message;
  std::shared_ptr<mocks::can::SlcanPtyAdapter> shared_adapter = std::move(*adapter);
  auto server = HeadPtyServer::start(ServedHead(1, mocks::sim::HeadConfig{}, kFirstNs, kCycleNs),
                                     WallCycle::of(kCycleNs, 100'000'000, 100'000'000), shared_adapter);
  ASSERT_TRUE(server) << server.error().message;
  drivers::can::SlcanBus bus(drivers::can::SlcanConfig{link.string()});
  ASSERT_TRUE(bus.start());
  drivers::can::PtuDecoder decoder;
  const auto receive_for = [&](std::chrono::milliseconds duration) {
    std::optional<hal::HeadJointSample> latest;
    const auto until = std::chrono::steady_clock::now() + duration;
    while (std::chrono::steady_clock::now() < until) {
      auto frame = bus.receive(std::chrono::milliseconds(50));
      if (!frame) continue;
      const drivers::can::PtuDecodeResult result = decoder.push(*frame);
      if (result.sample) latest = result.sample;
    }
    return latest;
  };
  ASSERT_TRUE(receive_for(std::chrono::milliseconds(300)));
  EXPECT_GE(decoder.statistics().samples, 15U) << "100 Hz for 0.3 s";
  ASSERT_TRUE(bus.send(command(ptu::CommandMode::kPosition, 10, 0, 1)));
  const auto latest = receive_for(std::chrono::milliseconds(600));
  ASSERT_TRUE(latest);
  EXPECT_NEAR(latest->pan_rad, 10 * kRadPerDeg, kToleranceRad) << "10 deg at 60 deg/s";
  EXPECT_EQ(decoder.statistics().last_command_counter, 1);
  EXPECT_EQ(decoder.statistics().last_command_result, ptu::CommandResult::kAccepted);
  bus.stop();
  EXPECT_LE(decoder.statistics().rejected_total(), 1U) << "at most a sample cut by opening the channel";
  EXPECT_EQ((*server)->statistics().head.commands, 1U);
  EXPECT_EQ((*server)->statistics().refused, 0U);
}

}  // namespace
}  // namespace ravon::fake_stereo
