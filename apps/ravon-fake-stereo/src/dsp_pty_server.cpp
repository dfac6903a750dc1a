#include "fake_stereo/dsp_pty_server.hpp"

#include "drivers/can/dsp_protocol.hpp"

namespace ravon::fake_stereo {

hal::Result<std::unique_ptr<DspPtyServer>> DspPtyServer::start(
    DspTimeline timeline, std::int64_t camera_period_ns,
    std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter) {
  if (timeline.samples.empty() || timeline.frame_period_ns <= 0 || camera_period_ns <= 0) {
    return hal::make_error(hal::ErrorCode::kConfig, "the DSP server needs samples and frame periods");
  }
  if (!adapter) return hal::make_error(hal::ErrorCode::kConfig, "the DSP server needs an SLCAN adapter");
  const WallCycle cycle = WallCycle::of(timeline.cycle_ns, timeline.frame_period_ns, camera_period_ns);
  std::unique_ptr<DspPtyServer> server(new DspPtyServer(std::move(timeline), cycle, std::move(adapter)));
  server->thread_ = std::jthread([raw = server.get()](const std::stop_token& stop) { raw->serve(stop); });
  return server;
}

DspPtyServer::DspPtyServer(DspTimeline timeline, WallCycle cycle,
                           std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter)
    : timeline_(std::move(timeline)), cycle_(cycle), adapter_(std::move(adapter)) {}

DspPtyServer::~DspPtyServer() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

DspServerStatistics DspPtyServer::statistics() const {
  return {counters_.sent.load(), counters_.channel_closed.load(), counters_.refused.load()};
}

void DspPtyServer::serve(const std::stop_token& stop) {
  const auto wall_offset = [&](std::size_t i) { return cycle_.wall_offset(timeline_.offset_ns[i]); };
  const std::int64_t now = wall_ns();
  std::int64_t cycle = now / cycle_.cycle_wall_ns;
  std::size_t index = 0;
  while (index < timeline_.samples.size() && cycle * cycle_.cycle_wall_ns + wall_offset(index) < now) ++index;
  while (!stop.stop_requested()) {
    if (index == timeline_.samples.size()) {
      index = 0;
      ++cycle;
    }
    if (!sleep_until_wall(cycle * cycle_.cycle_wall_ns + wall_offset(index), stop)) break;
    const auto frames = drivers::can::dsp::encode_sample(timeline_.repeated(index, cycle));
    ++index;
    send_due(*adapter_, frames, counters_);
  }
}

}  // namespace ravon::fake_stereo
