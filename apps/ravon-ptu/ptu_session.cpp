#include "ptu_session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ravon::apps::ptu {
namespace {

namespace protocol = drivers::can::ptu;
using namespace std::chrono_literals;

std::string angles(double pan_deg, double tilt_deg) {
  char text[64];
  std::snprintf(text, sizeof text, "pan %.2f deg, tilt %.2f deg", pan_deg, tilt_deg);
  return text;
}

}  // namespace

PtuSession::PtuSession(hal::CanBus& bus, std::string bus_name, const std::atomic<bool>& stop)
    : bus_(bus), bus_name_(std::move(bus_name)), stop_(stop) {}

std::string PtuSession::seconds(std::chrono::milliseconds duration) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", static_cast<double>(duration.count()) / 1000.0);
  return text;
}

hal::Result<bool> PtuSession::receive(Clock::time_point deadline) {
  if (stop_) return hal::make_error(hal::ErrorCode::kStopped, "interrupted");
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  auto frame = bus_.receive(std::clamp(left, 0ms, 100ms));
  if (frame) return monitor_.on_frame(*frame);
  switch (frame.error().code) {
    case hal::ErrorCode::kTimeout:
      return false;
    case hal::ErrorCode::kEndOfStream:
    case hal::ErrorCode::kStopped:
      return tl::unexpected(frame.error());
    default:
      spdlog::warn("{}", frame.error().message);  // a lost adapter comes back by itself; keep trying
      return false;
  }
}

hal::Status PtuSession::wait_for_unit(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    auto sample = receive(deadline);
    if (!sample) return tl::unexpected(sample.error());
    if (*sample) return {};
  }
  const drivers::can::PtuDecoderStatistics& s = monitor_.statistics();
  if (s.frames == 0) {
    return hal::make_error(hal::ErrorCode::kTimeout,
                           "no pan/tilt unit frames on " + bus_name_ + " in " + seconds(timeout));
  }
  return hal::make_error(hal::ErrorCode::kTimeout, "no valid pan/tilt unit sample on " + bus_name_ + " in " +
                                                       seconds(timeout) + ": " + monitor_.state_line());
}

hal::Status PtuSession::listen(std::chrono::milliseconds duration) {
  const auto deadline = Clock::now() + duration;
  while (Clock::now() < deadline) {
    if (auto sample = receive(deadline); !sample) return tl::unexpected(sample.error());
  }
  return {};
}

hal::Result<Acknowledgement> PtuSession::command(protocol::CommandFrame command,
                                                 std::chrono::milliseconds timeout) {
  const drivers::can::PtuDecoderStatistics& s = monitor_.statistics();
  // A counter the unit's last acknowledgement does not carry, so that its answer cannot be an old one.
  command.counter = static_cast<std::uint8_t>(s.last_command_counter + 1);
  if (auto sent = bus_.send(protocol::encode(command)); !sent) return tl::unexpected(sent.error());
  sent_at_ = Clock::now();
  const auto deadline = sent_at_ + timeout;
  while (Clock::now() < deadline) {
    if (auto sample = receive(deadline); !sample) return tl::unexpected(sample.error());
    if (s.last_command_counter == command.counter &&
        s.last_command_result != protocol::CommandResult::kNoCommandYet) {
      return Acknowledgement{command.counter, s.last_command_result, Clock::now() - sent_at_};
    }
  }
  return hal::make_error(hal::ErrorCode::kTimeout,
                         "the pan/tilt unit on " + bus_name_ + " did not acknowledge command " +
                             std::to_string(command.counter) + " in " + seconds(timeout));
}

hal::Result<std::chrono::nanoseconds> PtuSession::wait_reached(double pan_deg, double tilt_deg,
                                                               double tolerance_deg,
                                                               std::chrono::milliseconds timeout) {
  const auto reached = [&] {
    const auto& latest = monitor_.latest();
    return latest && std::abs(latest->pan_rad * kDegPerRad - pan_deg) <= tolerance_deg &&
           std::abs(latest->tilt_rad * kDegPerRad - tilt_deg) <= tolerance_deg;
  };
  const auto deadline = sent_at_ + timeout;
  while (Clock::now() < deadline) {
    auto sample = receive(deadline);
    if (!sample) return tl::unexpected(sample.error());
    if (*sample && reached()) return Clock::now() - sent_at_;
  }
  return hal::make_error(hal::ErrorCode::kTimeout, "the pan/tilt unit on " + bus_name_ + " did not reach " +
                                                       angles(pan_deg, tilt_deg) + " within " +
                                                       seconds(timeout) + ": " + monitor_.state_line());
}

}  // namespace ravon::apps::ptu
