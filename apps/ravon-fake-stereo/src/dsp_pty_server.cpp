#include "fake_stereo/dsp_pty_server.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>

#include "drivers/can/dsp_protocol.hpp"

namespace ravon::fake_stereo {
namespace {

using WallClock = std::chrono::system_clock;

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(WallClock::now().time_since_epoch()).count();
}

}  // namespace

hal::Result<std::unique_ptr<DspPtyServer>> DspPtyServer::start(DspTimeline timeline,
                                                               std::int64_t camera_period_ns,
                                                               const std::filesystem::path& link) {
  if (timeline.samples.empty() || timeline.frame_period_ns <= 0 || camera_period_ns <= 0) {
    return hal::make_error(hal::ErrorCode::kConfig, "the DSP server needs samples and frame periods");
  }
  auto adapter = mocks::can::SlcanPtyAdapter::create(link);
  if (!adapter) return tl::unexpected(adapter.error());
  std::unique_ptr<DspPtyServer> server(
      new DspPtyServer(std::move(timeline), camera_period_ns, std::move(*adapter)));
  server->thread_ = std::jthread([raw = server.get()](const std::stop_token& stop) { raw->serve(stop); });
  return server;
}

DspPtyServer::DspPtyServer(DspTimeline timeline, std::int64_t camera_period_ns,
                           std::unique_ptr<mocks::can::SlcanPtyAdapter> adapter)
    : timeline_(std::move(timeline)), camera_period_ns_(camera_period_ns), adapter_(std::move(adapter)) {}

DspPtyServer::~DspPtyServer() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

DspServerStatistics DspPtyServer::statistics() const {
  return {sent_.load(), channel_closed_.load(), refused_.load()};
}

void DspPtyServer::serve(const std::stop_token& stop) {
  // Source time to wall time: the cameras send frame i of the cycle at cycle start + i x camera period.
  const double scale =
      static_cast<double>(camera_period_ns_) / static_cast<double>(timeline_.frame_period_ns);
  const auto wall_offset = [&](std::size_t i) {
    return static_cast<std::int64_t>(static_cast<double>(timeline_.offset_ns[i]) * scale);
  };
  const std::int64_t cycle_wall_ns =
      static_cast<std::int64_t>(static_cast<double>(timeline_.cycle_ns) * scale);
  const std::int64_t now = wall_ns();
  std::int64_t cycle = now / cycle_wall_ns;
  std::size_t index = 0;
  while (index < timeline_.samples.size() && cycle * cycle_wall_ns + wall_offset(index) < now) ++index;
  std::mutex mutex;
  std::condition_variable_any wake;
  std::unique_lock lock(mutex);
  while (!stop.stop_requested()) {
    if (index == timeline_.samples.size()) {
      index = 0;
      ++cycle;
    }
    const WallClock::time_point due{std::chrono::duration_cast<WallClock::duration>(
        std::chrono::nanoseconds(cycle * cycle_wall_ns + wall_offset(index)))};
    if (wake.wait_until(lock, stop, due, [] { return false; }) || stop.stop_requested()) break;
    const auto frames = drivers::can::dsp::encode_sample(timeline_.repeated(index, cycle));
    ++index;
    // An adapter forwards the bus only while its host has the channel open; what is due before is gone.
    if (!adapter_->channel_open()) {
      channel_closed_ += frames.size();
      continue;
    }
    for (const hal::CanFrame& frame : frames) {
      if (adapter_->send(frame)) {
        ++sent_;
      } else {
        ++refused_;
      }
    }
  }
}

}  // namespace ravon::fake_stereo
