#pragma once
#include <cstdint>
#include <memory>
#include <span>

#include "hal/head.hpp"
#include "hal/wheels.hpp"
#include "mocks/can/scripted_can_bus.hpp"

namespace ravon::mocks::can {

// The vehicle's CAN bus as the simulator drives it: the encoder DSP's frames for every wheel sample
// (DspEmitter) and the pan/tilt unit's for every head report (PtuEmitter), merged in the order they arrive
// on the host, then the end of the script. Either list may be empty.
std::unique_ptr<ScriptedCanBus> simulated_vehicle_bus(std::span<const hal::WheelSample> wheels,
                                                      std::span<const hal::HeadJointSample> head,
                                                      std::uint32_t bitrate = 500'000);

}  // namespace ravon::mocks::can
