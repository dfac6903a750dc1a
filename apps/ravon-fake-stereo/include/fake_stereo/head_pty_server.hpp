#pragma once
// The bench's pan/tilt unit beside the encoder DSP on the same emulated SLCAN adapter: each sample of the
// served unit (fake_stereo/served_head.hpp) sent when its time comes round on the cameras' wall cycle, and
// the commands the host transmits on the adapter taken at the next sample and acknowledged in its time
// stamp frame. It takes every frame the host transmits; those that are no command are counted.
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "fake_stereo/adapter_sender.hpp"
#include "fake_stereo/served_head.hpp"
#include "fake_stereo/wall_cycle.hpp"
#include "mocks/can/slcan_pty_adapter.hpp"

namespace ravon::fake_stereo {

struct HeadServerStatistics {
  std::uint64_t sent = 0;            // frames written to the adapter
  std::uint64_t channel_closed = 0;  // frames due while the host had not opened the channel (not buffered)
  std::uint64_t refused = 0;         // frames the adapter could not write
  ServedHeadStatistics head;         // the host's frames
};

class HeadPtyServer {
 public:
  // `cycle`: the served frames' cycle on the wall clock, the DSP's (WallCycle::of its timeline).
  static hal::Result<std::unique_ptr<HeadPtyServer>> start(
      ServedHead head, WallCycle cycle, std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter);
  ~HeadPtyServer();
  HeadPtyServer(const HeadPtyServer&) = delete;
  HeadPtyServer& operator=(const HeadPtyServer&) = delete;

  HeadServerStatistics statistics() const;

 private:
  HeadPtyServer(ServedHead head, WallCycle cycle, std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter);
  void serve(const std::stop_token& stop);

  ServedHead head_;  // the serving thread's
  WallCycle cycle_;
  std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter_;
  AdapterCounters counters_;
  std::atomic<std::uint64_t> commands_{0}, refused_frames_{0}, foreign_frames_{0};
  std::jthread thread_;
};

}  // namespace ravon::fake_stereo
