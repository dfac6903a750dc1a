#pragma once
// The writer loop that OdometryFeed and HeadFeed share: pulls a source until a stop request, its end or a
// failure, and tells the feed what happened. A timeout is nothing; a disconnected bus is retried and told
// once per disconnection; any error but kTimeout, kInvalidData, kDisconnected and kEndOfStream ends it.
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "hal/result.hpp"

namespace ravon::odometry_input::detail {

inline constexpr auto kPollTimeout = std::chrono::milliseconds(100);
inline constexpr auto kDisconnectedRetry = std::chrono::milliseconds(20);

enum class PumpEvent {
  kRejected,      // the source refused a sample (kInvalidData)
  kDisconnected,  // the first kDisconnected of a disconnection
  kFailed,        // an error that ends the stream (logged here); kEnded follows
  kEnded,         // the last call: the stream ended or failed
};

// `source->next(timeout)`, `write(sample)` and `on(PumpEvent)` run on the calling thread; `what` names the
// source in the log ("odometry source").
template <typename Source, typename Write, typename On>
void pump(Source& source, const std::atomic<bool>& stop, const char* what, Write&& write, On&& on) {
  bool disconnected = false;
  while (!stop.load()) {
    auto sample = source.next(kPollTimeout);
    if (sample) {
      disconnected = false;
      write(*sample);
      continue;
    }
    const hal::Error& error = sample.error();
    switch (error.code) {
      case hal::ErrorCode::kTimeout:
        continue;
      case hal::ErrorCode::kInvalidData:
        on(PumpEvent::kRejected);
        continue;
      case hal::ErrorCode::kDisconnected:
        if (!disconnected) {
          spdlog::warn("{}: {}", what, error.message);
          on(PumpEvent::kDisconnected);
        }
        disconnected = true;
        std::this_thread::sleep_for(kDisconnectedRetry);
        continue;
      case hal::ErrorCode::kEndOfStream:
        break;
      default:
        spdlog::error("{}: {}", what, error.message);
        on(PumpEvent::kFailed);
        break;
    }
    on(PumpEvent::kEnded);
    return;
  }
}

// Whether `history` holds a sample at or after `t` (its newest one's mapped time).
template <typename History>
bool covers(const History& history, hal::SystemTime t) {
  const auto newest = history.newest();
  return newest && newest->stamps.system && newest->stamps.system->ns >= t.ns;
}

}  // namespace ravon::odometry_input::detail
