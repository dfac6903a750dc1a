#pragma once
// Where the cycle of served frames lies on the wall clock (CLOCK_REALTIME, as Aravis's fake camera's frame
// boundaries): the fake cameras send frame i of a repetition at its start + i x their frame period, and a
// repetition starts at every multiple of the cycle's wall length. The servers beside the cameras (the
// encoder DSP's, the pan/tilt unit's) send each sample when its time in the cycle comes round on it.
#include <chrono>
#include <cstdint>
#include <stop_token>

namespace ravon::fake_stereo {

struct WallCycle {
  double scale = 1;  // wall ns per ns of the source's time: the cameras' frame period over the source's
  std::int64_t cycle_wall_ns = 0;

  // The periods and the cycle must be positive (the servers check).
  static WallCycle of(std::int64_t source_cycle_ns, std::int64_t source_frame_period_ns,
                      std::int64_t camera_period_ns);
  std::int64_t wall_offset(std::int64_t source_ns) const {
    return static_cast<std::int64_t>(static_cast<double>(source_ns) * scale);
  }
  std::int64_t source_offset(std::int64_t wall_ns) const {
    return static_cast<std::int64_t>(static_cast<double>(wall_ns) / scale);
  }
};

// The wall clock now, ns since the epoch.
std::int64_t wall_ns();
// Sleeps until the wall clock reads `wall_ns`; false when `stop` was requested first.
bool sleep_until_wall(std::int64_t wall_ns, const std::stop_token& stop);

}  // namespace ravon::fake_stereo
