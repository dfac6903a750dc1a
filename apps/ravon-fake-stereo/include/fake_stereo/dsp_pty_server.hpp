#pragma once
// The bench's encoder DSP, in step with the fake cameras: its CAN frames on an SLCAN adapter emulated on a
// pty, each sample sent when its offset in the cycle comes round on the same wall clock (fake_stereo/
// wall_cycle.hpp) by which the cameras pick the frame they send.
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "fake_stereo/adapter_sender.hpp"
#include "fake_stereo/dsp_timeline.hpp"
#include "fake_stereo/wall_cycle.hpp"
#include "mocks/can/slcan_pty_adapter.hpp"

namespace ravon::fake_stereo {

struct DspServerStatistics {
  std::uint64_t sent = 0;            // frames written to the adapter
  std::uint64_t channel_closed = 0;  // frames due while the host had not opened the channel (not buffered)
  std::uint64_t refused = 0;         // frames the adapter could not write
};

class DspPtyServer {
 public:
  // `camera_period_ns`: the cameras' frame period on the wall clock (it scales the source's time). The
  // adapter may be shared with the other servers of the same bus (the pan/tilt unit's).
  static hal::Result<std::unique_ptr<DspPtyServer>> start(
      DspTimeline timeline, std::int64_t camera_period_ns,
      std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter);
  ~DspPtyServer();
  DspPtyServer(const DspPtyServer&) = delete;
  DspPtyServer& operator=(const DspPtyServer&) = delete;

  DspServerStatistics statistics() const;

 private:
  DspPtyServer(DspTimeline timeline, WallCycle cycle, std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter);
  void serve(const std::stop_token& stop);

  DspTimeline timeline_;
  WallCycle cycle_;
  std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter_;
  AdapterCounters counters_;
  std::jthread thread_;
};

}  // namespace ravon::fake_stereo
