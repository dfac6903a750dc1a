#pragma once
#include <cstdint>

#include "hal/time.hpp"

namespace ravon::hal {

// One pan/tilt unit sample: the camera head's two joint angles, on the unit's own clock.
struct HeadJointSample {
  Stamps stamps;  // unit time and host arrival
  std::uint32_t sequence = 0;
  double pan_rad = 0;
  double tilt_rad = 0;
  std::uint16_t status = 0;  // unit status flags, see the PTU protocol
};

}  // namespace ravon::hal
