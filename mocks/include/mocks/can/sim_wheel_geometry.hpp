#pragma once
// The wheel geometry that the kinematics need to turn the simulated DSP's samples back into motion.
#include "drivers/can/wheel_geometry.hpp"
#include "mocks/sim/config.hpp"

namespace ravon::mocks::can {

drivers::can::WheelGeometry wheel_geometry_of(const sim::WheelConfig& wheels);

}  // namespace ravon::mocks::can
