#pragma once
#include <array>
#include <cstdint>

#include "hal/time.hpp"

namespace ravon::hal {

// One encoder DSP sample: what the DSP measured, in its own units and on its own clock.
struct WheelSample {
  static constexpr std::size_t kMaxWheels = 4;  // order: front-left, front-right, rear-left, rear-right

  Stamps stamps;              // DSP time and host arrival
  std::uint32_t sequence = 0;
  std::array<std::int64_t, kMaxWheels> ticks{};     // cumulative encoder ticks per wheel (unwrapped)
  std::array<double, kMaxWheels> steering_rad{};    // steering angle per wheel, left positive
  std::uint16_t status = 0;                         // DSP status flags, see the DSP protocol
};

}  // namespace ravon::hal
