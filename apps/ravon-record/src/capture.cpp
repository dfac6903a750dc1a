#include "record/capture.hpp"

#include <chrono>
#include <thread>

namespace ravon::record {
namespace {

using namespace std::chrono_literals;
constexpr auto kCanGrace = 2s;

void capture_can(hal::CanBus& bus, Recorder& recorder, const std::atomic<bool>& done,
                 std::atomic<std::uint64_t>& errors, std::atomic<bool>& ended) {
  while (!done) {
    auto frame = bus.receive(50ms);
    if (frame) {
      recorder.offer_can(*frame);
      continue;
    }
    const hal::ErrorCode code = frame.error().code;
    if (code == hal::ErrorCode::kEndOfStream || code == hal::ErrorCode::kStopped) {
      ended = true;
      return;
    }
    if (code != hal::ErrorCode::kTimeout) {
      ++errors;
      std::this_thread::sleep_for(20ms);  // a vanished adapter reports at once; do not spin
    }
  }
}

}  // namespace

hal::Result<CaptureSummary> run_capture(RecordSources& sources, Recorder& recorder,
                                        const std::atomic<bool>& stop, const CaptureLimits& limits,
                                        const PairTap& tap) {
  if (sources.can) {
    if (auto status = sources.can->start(); !status) return tl::unexpected(status.error());
  }
  if (auto status = sources.camera->start(); !status) {
    if (sources.can) sources.can->stop();
    return tl::unexpected(status.error());
  }
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> can_errors{0};
  std::atomic<bool> can_ended{false};
  std::thread can_thread;
  if (sources.can) {
    can_thread = std::thread([&] { capture_can(*sources.can, recorder, done, can_errors, can_ended); });
  }

  CaptureSummary summary;
  const auto started = std::chrono::steady_clock::now();
  const auto out_of_time = [&] {
    return limits.duration_s > 0 &&
           std::chrono::steady_clock::now() - started >= std::chrono::duration<double>(limits.duration_s);
  };
  while (!stop && !out_of_time() && !recorder.failure() &&
         (limits.max_pairs == 0 || summary.pairs_received < limits.max_pairs)) {
    auto pair = sources.camera->receive(100ms);
    if (!pair) {
      const hal::ErrorCode code = pair.error().code;
      if (code == hal::ErrorCode::kEndOfStream) {
        summary.source_ended = true;
        break;
      }
      if (code != hal::ErrorCode::kTimeout) ++summary.camera_errors;
      continue;
    }
    ++summary.pairs_received;
    if (tap) tap(*pair);
    recorder.offer_pair(std::move(*pair));
  }
  sources.camera->stop();
  // After a finite camera source, a finite CAN source (the simulated DSP, a replay) gets a moment to play
  // to its end; a live bus is simply stopped.
  const auto grace_end = std::chrono::steady_clock::now() + kCanGrace;
  while (summary.source_ended && sources.can && !can_ended && !stop && !recorder.failure() &&
         std::chrono::steady_clock::now() < grace_end) {
    std::this_thread::sleep_for(10ms);
  }
  done = true;
  if (can_thread.joinable()) can_thread.join();
  if (sources.can) sources.can->stop();
  summary.can_errors = can_errors;
  return summary;
}

}  // namespace ravon::record
