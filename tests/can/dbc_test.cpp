// The DBC file is the protocol's written form: decode the codec's frames with a generic reader of
// that file and check that every signal says what the codec meant.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "drivers/can/dsp_protocol.hpp"

namespace dsp = ravon::drivers::can::dsp;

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
  auto raw = static_cast<std::int64_t>(dsp::read_bits(frame.data.data(), signal.start, signal.length));
  if (signal.is_signed && raw >= (std::int64_t{1} << (signal.length - 1)))
    raw -= std::int64_t{1} << signal.length;
  return static_cast<double>(raw) * signal.factor;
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
  for (const auto* message : {&ticks, &steering, &time_status}) EXPECT_EQ(message->length, dsp::kFrameLength);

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
                dsp::checksum(frames[f].id, frames[f].data.data()));
    }
  }
}
