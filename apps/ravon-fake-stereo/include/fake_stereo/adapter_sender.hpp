#pragma once
// Frames that a server beside the fake cameras puts on the emulated SLCAN adapter when they are due, counted
// for its statistics from any thread.
#include <atomic>
#include <cstdint>
#include <span>

#include "hal/can.hpp"
#include "mocks/can/slcan_pty_adapter.hpp"

namespace ravon::fake_stereo {

struct AdapterCounters {
  std::atomic<std::uint64_t> sent{0};            // frames written to the adapter
  std::atomic<std::uint64_t> channel_closed{0};  // frames due while the host had the channel closed (gone)
  std::atomic<std::uint64_t> refused{0};         // frames the adapter could not write
};

// An adapter forwards the bus only while its host has the channel open; what is due before is gone.
void send_due(mocks::can::SlcanPtyAdapter& adapter, std::span<const hal::CanFrame> frames,
              AdapterCounters& counters);

}  // namespace ravon::fake_stereo
