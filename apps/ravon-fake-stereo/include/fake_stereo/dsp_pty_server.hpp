#pragma once
// The bench's encoder DSP, in step with the fake cameras: its CAN frames on an SLCAN adapter emulated on a
// pty, each sample sent when its offset in the cycle comes round on the same wall clock (CLOCK_REALTIME,
// as Aravis's fake camera's frame boundaries) by which the cameras pick the frame they send.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <thread>

#include "fake_stereo/dsp_timeline.hpp"
#include "mocks/can/slcan_pty_adapter.hpp"

namespace ravon::fake_stereo {

struct DspServerStatistics {
  std::uint64_t sent = 0;            // frames written to the adapter
  std::uint64_t channel_closed = 0;  // frames due while the host had not opened the channel (not buffered)
  std::uint64_t refused = 0;         // frames the adapter could not write
};

class DspPtyServer {
 public:
  // `camera_period_ns`: the cameras' frame period on the wall clock (it scales the source's time).
  static hal::Result<std::unique_ptr<DspPtyServer>> start(DspTimeline timeline, std::int64_t camera_period_ns,
                                                          const std::filesystem::path& link);
  ~DspPtyServer();
  DspPtyServer(const DspPtyServer&) = delete;
  DspPtyServer& operator=(const DspPtyServer&) = delete;

  const std::string& slave_path() const { return adapter_->slave_path(); }
  DspServerStatistics statistics() const;

 private:
  DspPtyServer(DspTimeline timeline, std::int64_t camera_period_ns,
               std::unique_ptr<mocks::can::SlcanPtyAdapter> adapter);
  void serve(const std::stop_token& stop);

  DspTimeline timeline_;
  std::int64_t camera_period_ns_;
  std::unique_ptr<mocks::can::SlcanPtyAdapter> adapter_;
  std::atomic<std::uint64_t> sent_{0}, channel_closed_{0}, refused_{0};
  std::jthread thread_;
};

}  // namespace ravon::fake_stereo
