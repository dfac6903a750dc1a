// The DBC file is the protocol's written form: decode the codec's frames with a generic reader of
// that file and check that every signal says what the codec meant.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "drivers/can/dsp_protocol.hpp"
#include "drivers/can/frame_fields.hpp"
#include "drivers/can/ptu_protocol.hpp"

namespace can = ravon::drivers::can;
namespace dsp = ravon::drivers::can::dsp;
namespace ptu = ravon::drivers::can::ptu;

namespace {

struct Signal {
  int start = 0;
  int length = 0;
  bool is_signed = false;
  double factor = 1;
};

struct Message {
  std::uint32_t id = 0;
  int length = 0;
  std::map<std::string, Signal> signals;
};

std::map<std::string, Message> read_dbc(const std::string& path) {
  std::ifstream file(path);
  std::map<std::string, Message> messages;
  std::string line;
  Message* current = nullptr;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    std::string keyword;
    in >> keyword;
    if (keyword == "BO_") {
      Message message;
      std::string name;
      in >> message.id >> name >> message.length;
      name.pop_back();  // trailing ':'
      current = &(messages[name] = message);
    } else if (keyword == "SG_" && current != nullptr) {
      std::string name, colon, layout, scaling;
      in >> name >> colon >> layout >> scaling;
      Signal signal;
      char bar = 0, at = 0, order = 0, sign = 0, paren = 0, comma = 0;
      std::istringstream layout_in(layout);
      layout_in >> signal.start >> bar >> signal.length >> at >> order >> sign;
      EXPECT_EQ(order, '1') << name << ": the protocol is little-endian throughout";
      signal.is_signed = sign == '-';
      std::istringstream scaling_in(scaling);
      scaling_in >> paren >> signal.factor >> comma;
      current->signals[name] = signal;
    }
  }
  return messages;
}

double physical(const ravon::hal::CanFrame& frame, const Signal& signal) {
  auto raw = static_cast<std::int64_t>(can::read_bits(frame.data.data(), signal.start, signal.length));
  if (signal.is_signed && raw >= (std::int64_t{1} << (signal.length - 1)))
    raw -= std::int64_t{1} << signal.length;
  return static_cast<double>(raw) * signal.factor;
}

// No bit of the frame is left out of the description, none is described twice.
void expect_every_bit_in_exactly_one_signal(const std::string& name, const Message& message) {
  std::array<int, 64> signals_per_bit{};
  for (const auto& [signal_name, signal] : message.signals) {
    ASSERT_LE(signal.start + signal.length, 64) << name << "." << signal_name;
    for (int bit = signal.start; bit < signal.start + signal.length; ++bit) ++signals_per_bit[bit];
  }
  for (std::size_t bit = 0; bit < signals_per_bit.size(); ++bit)
    EXPECT_EQ(signals_per_bit[bit], 1) << name << " bit " << bit;
}

}  // namespace

TEST(DspDbc, DescribesExactlyWhatTheCodecEncodes) {
  const auto messages = read_dbc(RAVON_DSP_DBC);
  ASSERT_EQ(messages.size(), 3U) << "read " << RAVON_DSP_DBC;
  const auto& ticks = messages.at("DSP_WheelTicks");
  const auto& steering = messages.at("DSP_Steering");
  const auto& time_status = messages.at("DSP_TimeStatus");
  EXPECT_EQ(ticks.id, dsp::kWheelTicksId);
  EXPECT_EQ(steering.id, dsp::kSteeringId);
  EXPECT_EQ(time_status.id, dsp::kTimeStatusId);
  for (const auto& [name, message] : messages) {
    EXPECT_EQ(message.length, dsp::kFrameLength) << name;
    expect_every_bit_in_exactly_one_signal(name, message);
  }

  std::mt19937 random(42);
  std::uniform_int_distribution<std::int64_t> tick(-100000, 100000);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  const char* wheels[4] = {"FL", "FR", "RL", "RR"};
  for (int trial = 0; trial < 200; ++trial) {
    ravon::hal::WheelSample sample;
    sample.sequence = static_cast<std::uint32_t>(random());
    for (auto& t : sample.ticks) t = tick(random);
    for (auto& a : sample.steering_rad) a = angle(random);
    sample.status = static_cast<std::uint16_t>(random());
    sample.stamps.device = {.ticks = random(), .ticks_per_second = 1'000'000, .counter_bits = 32};
    const auto frames = dsp::encode_sample(sample);

    for (std::size_t w = 0; w < 4; ++w) {
      const auto expected_ticks = ((sample.ticks[w] % 4096) + 4096) % 4096;
      EXPECT_EQ(physical(frames[0], ticks.signals.at(std::string("Ticks") + wheels[w])), expected_ticks);
      EXPECT_NEAR(physical(frames[1], steering.signals.at(std::string("Steer") + wheels[w])),
                  sample.steering_rad[w], 0.0005 + 1e-12);
    }
    EXPECT_EQ(physical(frames[2], time_status.signals.at("TimestampUs")),
              static_cast<double>(sample.stamps.device.ticks));
    EXPECT_EQ(physical(frames[2], time_status.signals.at("Status")), sample.status);
    for (std::size_t f = 0; f < 3; ++f) {
      const auto& message = f == 0 ? ticks : (f == 1 ? steering : time_status);
      EXPECT_EQ(physical(frames[f], message.signals.at("Counter")), sample.sequence % 256);
      EXPECT_EQ(physical(frames[f], message.signals.at("Checksum")),
                can::checksum(frames[f].id, frames[f].data.data()));
    }
  }
}

TEST(PtuDbc, DescribesExactlyWhatTheCodecEncodes) {
  const auto messages = read_dbc(RAVON_PTU_DBC);
  ASSERT_EQ(messages.size(), 3U) << "read " << RAVON_PTU_DBC;
  const auto& angles = messages.at("PTU_JointAngles");
  const auto& time_stamp = messages.at("PTU_TimeStamp");
  const auto& command = messages.at("PTU_Command");
  EXPECT_EQ(angles.id, ptu::kJointAnglesId);
  EXPECT_EQ(time_stamp.id, ptu::kTimeStampId);
  EXPECT_EQ(command.id, ptu::kCommandId);
  for (const auto& [name, message] : messages) {
    EXPECT_EQ(message.length, ptu::kFrameLength) << name;
    expect_every_bit_in_exactly_one_signal(name, message);
  }

  std::mt19937 random(42);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
  for (int trial = 0; trial < 200; ++trial) {
    ravon::hal::HeadJointSample sample;
    sample.sequence = static_cast<std::uint32_t>(random());
    sample.pan_rad = angle(random);
    sample.tilt_rad = angle(random);
    sample.status = static_cast<std::uint16_t>(random());
    sample.stamps.device = {.ticks = random(), .ticks_per_second = 1'000'000, .counter_bits = 32};
    const auto frames = ptu::encode_sample(sample);
    EXPECT_NEAR(physical(frames[0], angles.signals.at("PanAngle")), sample.pan_rad * kDegreesPerRadian,
                0.005 + 1e-9);
    EXPECT_NEAR(physical(frames[0], angles.signals.at("TiltAngle")), sample.tilt_rad * kDegreesPerRadian,
                0.005 + 1e-9);
    EXPECT_EQ(physical(frames[0], angles.signals.at("Status")), sample.status);
    EXPECT_EQ(physical(frames[1], time_stamp.signals.at("TimestampUs")),
              static_cast<double>(sample.stamps.device.ticks));
    EXPECT_EQ(physical(frames[1], time_stamp.signals.at("CommandResult")), 255);

    const ptu::TimeStampFrame acknowledgement{
        .time_us = static_cast<std::uint32_t>(random()),
        .command_counter = static_cast<std::uint8_t>(random()),
        .command_result = static_cast<ptu::CommandResult>(static_cast<std::uint8_t>(random())),
        .counter = static_cast<std::uint8_t>(random())};
    const auto acknowledgement_frame = ptu::encode(acknowledgement);
    EXPECT_EQ(physical(acknowledgement_frame, time_stamp.signals.at("TimestampUs")), acknowledgement.time_us);
    EXPECT_EQ(physical(acknowledgement_frame, time_stamp.signals.at("CommandCounter")),
              acknowledgement.command_counter);
    EXPECT_EQ(physical(acknowledgement_frame, time_stamp.signals.at("CommandResult")),
              static_cast<std::uint8_t>(acknowledgement.command_result));

    const ptu::CommandFrame order{.mode = static_cast<ptu::CommandMode>(random() % 3),
                                  .pan = static_cast<std::int16_t>(random()),
                                  .tilt = static_cast<std::int16_t>(random()),
                                  .counter = static_cast<std::uint8_t>(random())};
    const auto command_frame = ptu::encode(order);
    EXPECT_EQ(physical(command_frame, command.signals.at("Mode")), static_cast<std::uint8_t>(order.mode));
    EXPECT_DOUBLE_EQ(physical(command_frame, command.signals.at("PanTarget")),
                     ptu::degrees_from_raw(order.pan));
    EXPECT_DOUBLE_EQ(physical(command_frame, command.signals.at("TiltTarget")),
                     ptu::degrees_from_raw(order.tilt));
    EXPECT_EQ(physical(command_frame, command.signals.at("Reserved")), 0);

    const std::array<std::pair<const ravon::hal::CanFrame*, const Message*>, 4> sealed = {
        {{&frames[0], &angles},
         {&frames[1], &time_stamp},
         {&acknowledgement_frame, &time_stamp},
         {&command_frame, &command}}};
    const std::array<std::uint32_t, 4> counters = {sample.sequence % 256, sample.sequence % 256,
                                                   acknowledgement.counter, order.counter};
    for (std::size_t f = 0; f < sealed.size(); ++f) {
      const auto& [frame, message] = sealed[f];
      EXPECT_EQ(physical(*frame, message->signals.at("Counter")), counters[f]) << f;
      EXPECT_EQ(physical(*frame, message->signals.at("Checksum")),
                can::checksum(frame->id, frame->data.data()))
          << f;
    }
  }
}
