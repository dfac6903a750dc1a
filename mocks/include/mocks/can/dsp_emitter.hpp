#pragma once
#include <cstdint>

#include "hal/wheels.hpp"
#include "mocks/can/scripted_can_bus.hpp"

namespace ravon::mocks::can {

// Puts wheel samples on a bus as the encoder DSP would: three protocol frames per sample, stamped on
// arrival at the sample's host time plus the frames' transmission time at `bitrate`.
class DspEmitter {
 public:
  explicit DspEmitter(ScriptedCanBus& bus, std::uint32_t bitrate = 500'000);

  void emit(const hal::WheelSample& sample);

 private:
  ScriptedCanBus& bus_;
  std::int64_t frame_time_ns_;
};

}  // namespace ravon::mocks::can
