#pragma once
// Talking to the unit: listening until it is heard, sending a command with a counter of its own and
// waiting for the unit's acknowledgement of it, waiting until the joints reach their targets.
#include <atomic>
#include <chrono>
#include <string>

#include "drivers/can/ptu_protocol.hpp"
#include "hal/can_bus.hpp"
#include "hal/result.hpp"
#include "ptu_monitor.hpp"

namespace ravon::apps::ptu {

struct Acknowledgement {
  std::uint8_t counter = 0;
  drivers::can::ptu::CommandResult result = drivers::can::ptu::CommandResult::kNoCommandYet;
  std::chrono::nanoseconds after{0};  // from the send
};

class PtuSession {
 public:
  // `bus` is started; `stop` ends every wait early (kStopped).
  PtuSession(hal::CanBus& bus, std::string bus_name, const std::atomic<bool>& stop);

  PtuMonitor& monitor() { return monitor_; }
  // Receives until a valid sample arrives; kTimeout names the bus and says what was heard.
  hal::Status wait_for_unit(std::chrono::milliseconds timeout);
  // Receives for `duration`.
  hal::Status listen(std::chrono::milliseconds duration);
  // Sends `command` with the counter after the unit's last acknowledged one and waits for its answer.
  hal::Result<Acknowledgement> command(drivers::can::ptu::CommandFrame command,
                                       std::chrono::milliseconds timeout);
  // Waits until both joints are within `tolerance_deg` of the targets; the time from the last command's send.
  hal::Result<std::chrono::nanoseconds> wait_reached(double pan_deg, double tilt_deg, double tolerance_deg,
                                                     std::chrono::milliseconds timeout);

 private:
  using Clock = std::chrono::steady_clock;
  // Receives one frame or waits at most until `deadline`; only an end of the stream, a stop or a lasting
  // error fails. True when the frame completed a sample.
  hal::Result<bool> receive(Clock::time_point deadline);
  static std::string seconds(std::chrono::milliseconds duration);

  hal::CanBus& bus_;
  std::string bus_name_;
  const std::atomic<bool>& stop_;
  PtuMonitor monitor_;
  Clock::time_point sent_at_{};
};

}  // namespace ravon::apps::ptu
