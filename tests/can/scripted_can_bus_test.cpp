#include "mocks/can/scripted_can_bus.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "drivers/can/dsp_decoder.hpp"
#include "mocks/can/dsp_emitter.hpp"

using namespace std::chrono_literals;
using ravon::hal::BusState;
using ravon::hal::CanFrame;
using ravon::hal::ErrorCode;
using ravon::mocks::can::ScriptedCanBus;

namespace {

CanFrame frame_with_id(std::uint32_t id) {
  CanFrame frame;
  frame.id = id;
  frame.length = 1;
  frame.data[0] = static_cast<std::uint8_t>(id);
  return frame;
}

}  // namespace

TEST(ScriptedCanBus, PlaysFramesInOrderThenEnds) {
  ScriptedCanBus bus;
  ASSERT_TRUE(bus.start());
  bus.push_frame(frame_with_id(1));
  bus.push_frame(frame_with_id(2));
  bus.finish();
  EXPECT_EQ(bus.receive(10ms)->id, 1U);
  EXPECT_EQ(bus.receive(10ms)->id, 2U);
  EXPECT_EQ(bus.receive(10ms).error().code, ErrorCode::kEndOfStream);
  EXPECT_EQ(bus.statistics().frames, 2U);
}

TEST(ScriptedCanBus, BurstBeyondTheQueueDropsAndCounts) {
  ScriptedCanBus bus(16);
  ASSERT_TRUE(bus.start());
  std::vector<CanFrame> burst;
  for (std::uint32_t id = 0; id < 40; ++id) burst.push_back(frame_with_id(id));
  bus.push_burst(burst);
  bus.finish();
  std::uint32_t received = 0;
  while (auto frame = bus.receive(10ms)) {
    EXPECT_EQ(frame->id, received);  // the first ones kept, in order
    ++received;
  }
  EXPECT_EQ(received, 16U);
  EXPECT_EQ(bus.statistics().drops, 24U);
}

TEST(ScriptedCanBus, GapReportsATimeout) {
  ScriptedCanBus bus;
  ASSERT_TRUE(bus.start());
  bus.push_frame(frame_with_id(1));
  bus.push_gap();
  bus.push_frame(frame_with_id(2));
  EXPECT_TRUE(bus.receive(10ms));
  EXPECT_EQ(bus.receive(10ms).error().code, ErrorCode::kTimeout);
  EXPECT_EQ(bus.receive(10ms)->id, 2U);
}

TEST(ScriptedCanBus, BusOffIsReportedLosesTrafficAndRecovers) {
  ScriptedCanBus bus;
  ASSERT_TRUE(bus.start());
  bus.push_state(BusState::kBusOff);
  bus.push_frame(frame_with_id(1));
  bus.push_state(BusState::kErrorActive);
  bus.push_frame(frame_with_id(2));
  const auto off = bus.receive(10ms);
  ASSERT_FALSE(off);
  EXPECT_EQ(off.error().code, ErrorCode::kDisconnected);
  EXPECT_EQ(bus.state(), BusState::kBusOff);
  EXPECT_FALSE(bus.send(frame_with_id(9)));
  const auto after = bus.receive(10ms);
  ASSERT_TRUE(after);
  EXPECT_EQ(after->id, 2U);
  EXPECT_EQ(bus.state(), BusState::kErrorActive);
  EXPECT_EQ(bus.statistics().drops, 1U);
}

TEST(ScriptedCanBus, GarbageIsRepeatableAndTheDecoderRefusesIt) {
  ScriptedCanBus a, b;
  ASSERT_TRUE(a.start() && b.start());
  a.push_garbage(500, 7, {});
  b.push_garbage(500, 7, {});
  a.finish();
  ravon::drivers::can::DspDecoder decoder;
  std::size_t delivered = 0;
  while (auto frame = a.receive(10ms)) {
    const auto twin = b.receive(10ms);
    ASSERT_TRUE(twin);
    EXPECT_EQ(frame->id, twin->id);
    EXPECT_EQ(frame->data, twin->data);
    if (decoder.push(*frame).sample) ++delivered;
  }
  EXPECT_EQ(delivered, 0U);
  EXPECT_GT(decoder.statistics().foreign_frames, 400U);
}

TEST(ScriptedCanBus, ProducerThreadAndConsumerThread) {
  ScriptedCanBus bus;
  ASSERT_TRUE(bus.start());
  ravon::mocks::can::DspEmitter emitter(bus);
  std::thread producer([&] {
    for (std::uint32_t i = 0; i < 200; ++i) {
      ravon::hal::WheelSample sample;
      sample.sequence = i;
      sample.ticks = {i * 3, i * 3, i * 3, i * 3};
      sample.stamps.device = {
          .ticks = 1000 + 10'000ULL * i, .ticks_per_second = 1'000'000, .counter_bits = 32};
      sample.stamps.host_arrival.ns = 5'000'000'000 + 10'000'000LL * i;
      emitter.emit(sample);
    }
    bus.finish();
  });
  ravon::drivers::can::DspDecoder decoder;
  std::vector<ravon::hal::WheelSample> samples;
  for (;;) {
    const auto frame = bus.receive(1s);
    if (!frame) {
      ASSERT_EQ(frame.error().code, ErrorCode::kEndOfStream) << frame.error().message;
      break;
    }
    if (auto result = decoder.push(*frame); result.sample) samples.push_back(*result.sample);
  }
  producer.join();
  ASSERT_EQ(samples.size(), 200U);
  EXPECT_EQ(samples.back().ticks[0], 199 * 3);
  EXPECT_GT(samples.back().stamps.host_arrival.ns, 5'000'000'000 + 10'000'000LL * 199);
}
