// One bus, several consumers: the encoder DSP's frames and the pan/tilt unit's through two endpoints of one
// SharedCanBus, each in order and alone, with overflow counted and the bus's errors reaching both.
#include "drivers/can/shared_can_bus.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "drivers/can/dsp_protocol.hpp"
#include "drivers/can/ptu_protocol.hpp"
#include "mocks/can/scripted_can_bus.hpp"

namespace ravon::drivers::can {
namespace {

using namespace std::chrono_literals;
using hal::CanFrame;
using hal::ErrorCode;
using mocks::can::ScriptedCanBus;

const std::vector<std::uint32_t> kDspIds{dsp::kWheelTicksId, dsp::kSteeringId, dsp::kTimeStatusId};
const std::vector<std::uint32_t> kPtuIds{ptu::kJointAnglesId, ptu::kTimeStampId};

CanFrame frame(std::uint32_t id, std::uint8_t serial) {
  CanFrame made;
  made.id = id;
  made.length = 1;
  made.data[0] = serial;
  return made;
}

struct Shared {
  ScriptedCanBus* bus = nullptr;  // owned by `shared`
  std::shared_ptr<SharedCanBus> shared;
};

Shared make_shared_bus(SharedCanBusConfig config = {}) {
  auto bus = std::make_unique<ScriptedCanBus>(100'000);
  ScriptedCanBus* observed = bus.get();
  auto shared = SharedCanBus::create(std::move(bus), config);
  EXPECT_TRUE(shared) << shared.error().message;
  return {observed, shared ? *shared : nullptr};
}

// Everything the endpoint receives up to the end of the stream.
std::vector<CanFrame> drain(hal::CanBus& endpoint) {
  std::vector<CanFrame> frames;
  for (;;) {
    auto next = endpoint.receive(2s);
    if (!next) {
      EXPECT_EQ(next.error().code, ErrorCode::kEndOfStream) << next.error().message;
      return frames;
    }
    frames.push_back(*next);
  }
}

TEST(SharedCanBus, EachEndpointGetsOnlyItsFramesInOrder) {
  Shared s = make_shared_bus();
  auto dsp = s.shared->endpoint(kDspIds);
  auto ptu = s.shared->endpoint(kPtuIds);
  ASSERT_TRUE(dsp->start());
  ASSERT_TRUE(ptu->start());
  for (std::uint8_t i = 0; i < 50; ++i) {
    s.bus->push_frame(frame(kDspIds[i % 3], i));
    if (i % 2 == 0) s.bus->push_frame(frame(kPtuIds[(i / 2) % 2], i));
    s.bus->push_frame(frame(0x123, i));  // nobody's
  }
  s.bus->finish();
  const std::vector<CanFrame> dsp_frames = drain(*dsp);
  const std::vector<CanFrame> ptu_frames = drain(*ptu);
  ASSERT_EQ(dsp_frames.size(), 50U);
  ASSERT_EQ(ptu_frames.size(), 25U);
  for (std::uint8_t i = 0; i < 50; ++i) {
    EXPECT_EQ(dsp_frames[i].id, kDspIds[i % 3]);
    EXPECT_EQ(dsp_frames[i].data[0], i);
  }
  for (std::uint8_t k = 0; k < 25; ++k) {
    EXPECT_EQ(ptu_frames[k].id, kPtuIds[k % 2]);
    EXPECT_EQ(ptu_frames[k].data[0], 2 * k);
  }
  EXPECT_EQ(dsp->statistics().frames, 50U);
  EXPECT_EQ(ptu->statistics().frames, 25U);
  EXPECT_EQ(dsp->statistics().drops, 0U);
}

TEST(SharedCanBus, AnEmptyListTakesEveryFrame) {
  Shared s = make_shared_bus();
  auto dsp = s.shared->endpoint(kDspIds);
  auto tap = s.shared->endpoint({});
  ASSERT_TRUE(dsp->start());
  ASSERT_TRUE(tap->start());
  s.bus->push_frame(frame(dsp::kWheelTicksId, 1));
  s.bus->push_frame(frame(0x7FF, 2));
  s.bus->finish();
  EXPECT_EQ(drain(*dsp).size(), 1U);
  EXPECT_EQ(drain(*tap).size(), 2U);
}

TEST(SharedCanBus, AFullQueueDropsAndCountsWithoutHoldingUpTheOthers) {
  Shared s = make_shared_bus({.queue_capacity = 4});
  auto dsp = s.shared->endpoint(kDspIds);
  auto ptu = s.shared->endpoint(kPtuIds);
  ASSERT_TRUE(dsp->start());
  ASSERT_TRUE(ptu->start());
  // The DSP's consumer is away while ten of its frames arrive; the unit's keeps up.
  std::vector<CanFrame> ptu_frames;
  for (std::uint8_t i = 0; i < 10; ++i) {
    s.bus->push_frame(frame(dsp::kWheelTicksId, i));
    s.bus->push_frame(frame(ptu::kJointAnglesId, i));
    auto next = ptu->receive(2s);
    ASSERT_TRUE(next) << next.error().message;
    ptu_frames.push_back(*next);
  }
  s.bus->finish();
  const std::vector<CanFrame> dsp_frames = drain(*dsp);
  ASSERT_EQ(dsp_frames.size(), 4U);
  for (std::uint8_t i = 0; i < 4; ++i) EXPECT_EQ(dsp_frames[i].data[0], i) << "the first ones kept";
  EXPECT_EQ(dsp->statistics().drops, 6U);
  EXPECT_EQ(dsp->statistics().frames, 4U);
  EXPECT_EQ(ptu_frames.size(), 10U);
  EXPECT_EQ(ptu->statistics().drops, 0U);
  EXPECT_TRUE(drain(*ptu).empty());
}

TEST(SharedCanBus, TheEndOfTheStreamReachesEveryEndpointAndOneStartedLater) {
  Shared s = make_shared_bus();
  auto dsp = s.shared->endpoint(kDspIds);
  auto ptu = s.shared->endpoint(kPtuIds);
  ASSERT_TRUE(dsp->start());
  ASSERT_TRUE(ptu->start());
  s.bus->push_frame(frame(dsp::kSteeringId, 7));
  s.bus->finish();
  EXPECT_EQ(drain(*dsp).size(), 1U);
  EXPECT_TRUE(drain(*ptu).empty());
  EXPECT_EQ(dsp->receive(10ms).error().code, ErrorCode::kEndOfStream) << "it stays ended";
  auto late = s.shared->endpoint(kPtuIds);
  ASSERT_TRUE(late->start());
  EXPECT_EQ(late->receive(1s).error().code, ErrorCode::kEndOfStream);
}

TEST(SharedCanBus, ADisconnectionReachesEveryEndpointInOrderWithItsFrames) {
  Shared s = make_shared_bus();
  auto dsp = s.shared->endpoint(kDspIds);
  auto ptu = s.shared->endpoint(kPtuIds);
  ASSERT_TRUE(dsp->start());
  ASSERT_TRUE(ptu->start());
  s.bus->push_frame(frame(dsp::kWheelTicksId, 1));
  s.bus->push_state(hal::BusState::kBusOff);
  s.bus->push_state(hal::BusState::kErrorActive);
  s.bus->push_frame(frame(dsp::kWheelTicksId, 2));
  s.bus->push_frame(frame(ptu::kTimeStampId, 3));
  s.bus->finish();
  EXPECT_EQ(dsp->receive(2s)->data[0], 1);
  EXPECT_EQ(dsp->receive(2s).error().code, ErrorCode::kDisconnected);
  EXPECT_EQ(dsp->receive(2s)->data[0], 2);
  EXPECT_EQ(ptu->receive(2s).error().code, ErrorCode::kDisconnected);
  EXPECT_EQ(ptu->receive(2s)->data[0], 3);
  EXPECT_TRUE(drain(*dsp).empty());
  EXPECT_TRUE(drain(*ptu).empty());
  EXPECT_EQ(dsp->statistics().errors, 1U) << "the bus's own count";
}

TEST(SharedCanBus, SendPassesThroughToTheBus) {
  Shared s = make_shared_bus();
  auto dsp = s.shared->endpoint(kDspIds);
  auto ptu = s.shared->endpoint(kPtuIds);
  EXPECT_EQ(ptu->send(frame(ptu::kCommandId, 1)).error().code, ErrorCode::kStopped);
  ASSERT_TRUE(dsp->start());
  ASSERT_TRUE(ptu->start());
  ASSERT_TRUE(ptu->send(frame(ptu::kCommandId, 9)));
  const auto sent = s.bus->sent();
  ASSERT_EQ(sent.size(), 1U);
  EXPECT_EQ(sent[0].id, ptu::kCommandId);
  EXPECT_EQ(sent[0].data[0], 9);
  EXPECT_EQ(ptu->state(), hal::BusState::kErrorActive);
}

TEST(SharedCanBus, TheBusRunsWhileAnEndpointIsStarted) {
  Shared s = make_shared_bus();
  auto dsp = s.shared->endpoint(kDspIds);
  auto ptu = s.shared->endpoint(kPtuIds);
  EXPECT_EQ(dsp->receive(10ms).error().code, ErrorCode::kStopped);
  ASSERT_TRUE(dsp->start());
  ASSERT_TRUE(ptu->start());
  dsp->stop();
  EXPECT_EQ(dsp->receive(10ms).error().code, ErrorCode::kStopped);
  s.bus->push_frame(frame(ptu::kJointAnglesId, 4));
  EXPECT_EQ(ptu->receive(2s)->data[0], 4) << "one endpoint stopping leaves the other running";
  ptu->stop();
  EXPECT_EQ(s.bus->send(frame(1, 1)).error().code, ErrorCode::kStopped) << "the last one stops the bus";
  ASSERT_TRUE(ptu->start());
  s.bus->push_frame(frame(ptu::kJointAnglesId, 5));
  EXPECT_EQ(ptu->receive(2s)->data[0], 5) << "and a start starts it again";
}

TEST(SharedCanBus, AStopWakesAWaitingReceive) {
  Shared s = make_shared_bus();
  auto ptu = s.shared->endpoint(kPtuIds);
  ASSERT_TRUE(ptu->start());
  std::jthread stopper([&] {
    std::this_thread::sleep_for(50ms);
    ptu->stop();
  });
  const auto before = std::chrono::steady_clock::now();
  EXPECT_EQ(ptu->receive(10s).error().code, ErrorCode::kStopped);
  EXPECT_LT(std::chrono::steady_clock::now() - before, 5s);
}

TEST(SharedCanBus, ConsumersOnTheirOwnThreadsGetEveryFrameInOrder) {
  Shared s = make_shared_bus({.queue_capacity = 100'000});
  auto dsp = s.shared->endpoint(kDspIds);
  auto ptu = s.shared->endpoint(kPtuIds);
  ASSERT_TRUE(dsp->start());
  ASSERT_TRUE(ptu->start());
  constexpr int kFrames = 5000;
  const auto consume = [](hal::CanBus& endpoint, std::vector<std::uint32_t>& order) {
    while (auto next = endpoint.receive(5s)) {
      order.push_back(next->data[0] | (static_cast<std::uint32_t>(next->data[1]) << 8));
    }
  };
  std::vector<std::uint32_t> dsp_order, ptu_order;
  {
    std::jthread dsp_consumer([&] { consume(*dsp, dsp_order); });
    std::jthread ptu_consumer([&] { consume(*ptu, ptu_order); });
    std::jthread commander([&] {
      for (std::uint8_t i = 0; i < 100; ++i) EXPECT_TRUE(ptu->send(frame(ptu::kCommandId, i)));
    });
    for (std::uint32_t i = 0; i < kFrames; ++i) {
      CanFrame next = frame(i % 2 == 0 ? dsp::kWheelTicksId : ptu::kJointAnglesId, 0);
      next.length = 2;
      next.data[0] = static_cast<std::uint8_t>(i);
      next.data[1] = static_cast<std::uint8_t>(i >> 8);
      s.bus->push_frame(next);
    }
    s.bus->finish();
  }
  ASSERT_EQ(dsp_order.size(), kFrames / 2U);
  ASSERT_EQ(ptu_order.size(), kFrames / 2U);
  for (std::uint32_t k = 0; k < kFrames / 2U; ++k) {
    EXPECT_EQ(dsp_order[k], 2 * k);
    EXPECT_EQ(ptu_order[k], 2 * k + 1);
  }
  EXPECT_EQ(s.bus->sent().size(), 100U);
}

TEST(SharedCanBus, RefusesNoBusAndAZeroQueue) {
  EXPECT_EQ(SharedCanBus::create(nullptr).error().code, ErrorCode::kConfig);
  EXPECT_EQ(SharedCanBus::create(std::make_unique<ScriptedCanBus>(), {.queue_capacity = 0}).error().code,
            ErrorCode::kConfig);
}

}  // namespace
}  // namespace ravon::drivers::can
