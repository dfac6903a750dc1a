#pragma once
// CAN frames played once on a mock bus, as fast as they are read: a recording's can0 stream, or any list.
#include <filesystem>
#include <memory>
#include <span>

#include "hal/result.hpp"
#include "mocks/can/scripted_can_bus.hpp"

namespace ravon::mocks::can {

// A finished bus holding all of `frames`: receive() gives them in order, then kEndOfStream.
std::unique_ptr<ScriptedCanBus> playback_bus(std::span<const hal::CanFrame> frames);

// The same for the can0 stream of a recording folder; its reader's error when the stream is unreadable.
hal::Result<std::unique_ptr<ScriptedCanBus>> recording_bus(const std::filesystem::path& recording);

}  // namespace ravon::mocks::can
