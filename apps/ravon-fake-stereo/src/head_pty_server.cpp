#include "fake_stereo/head_pty_server.hpp"

namespace ravon::fake_stereo {

hal::Result<std::unique_ptr<HeadPtyServer>> HeadPtyServer::start(
    ServedHead head, WallCycle cycle, std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter) {
  if (cycle.cycle_wall_ns <= 0 || cycle.scale <= 0) {
    return hal::make_error(hal::ErrorCode::kConfig, "the pan/tilt unit's server needs a wall cycle");
  }
  if (!adapter)
    return hal::make_error(hal::ErrorCode::kConfig, "the pan/tilt unit's server needs an SLCAN adapter");
  std::unique_ptr<HeadPtyServer> server(new HeadPtyServer(std::move(head), cycle, std::move(adapter)));
  server->thread_ = std::jthread([raw = server.get()](const std::stop_token& stop) { raw->serve(stop); });
  return server;
}

HeadPtyServer::HeadPtyServer(ServedHead head, WallCycle cycle,
                             std::shared_ptr<mocks::can::SlcanPtyAdapter> adapter)
    : head_(std::move(head)), cycle_(cycle), adapter_(std::move(adapter)) {}

HeadPtyServer::~HeadPtyServer() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

HeadServerStatistics HeadPtyServer::statistics() const {
  return {.sent = counters_.sent.load(),
          .channel_closed = counters_.channel_closed.load(),
          .refused = counters_.refused.load(),
          .head = {.commands = commands_.load(),
                   .refused_frames = refused_frames_.load(),
                   .foreign_frames = foreign_frames_.load()}};
}

void HeadPtyServer::serve(const std::stop_token& stop) {
  // Unit time 0 is the start of the cycle's repetition the server starts in.
  const std::int64_t now = wall_ns();
  const std::int64_t epoch = now / cycle_.cycle_wall_ns * cycle_.cycle_wall_ns;
  std::uint64_t index = head_.first_index_at(cycle_.source_offset(now - epoch));
  while (sleep_until_wall(epoch + cycle_.wall_offset(head_.due_ns(index)), stop)) {
    while (auto frame = adapter_->take_transmitted()) head_.on_host_frame(*frame, index);
    const ServedHeadStatistics& host = head_.statistics();
    commands_ = host.commands;
    refused_frames_ = host.refused_frames;
    foreign_frames_ = host.foreign_frames;
    const auto frames = head_.sample(index);
    ++index;
    send_due(*adapter_, frames, counters_);
  }
}

}  // namespace ravon::fake_stereo
