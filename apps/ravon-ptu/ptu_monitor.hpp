#pragma once
// The bench view of the pan/tilt unit: frames in, its state out (joint angles, status flags, sample rate,
// missed and refused samples, the acknowledgement of the last command).
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>

#include "drivers/can/ptu_decoder.hpp"
#include "hal/can.hpp"
#include "hal/head.hpp"

namespace ravon::apps::ptu {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// "moving, at limit", or "none".
std::string status_words(std::uint16_t status);
// "accepted", "beyond joint limits", ... ("result 7" for a value the protocol does not name).
std::string to_words(drivers::can::ptu::CommandResult result);

class PtuMonitor {
 public:
  explicit PtuMonitor(drivers::can::PtuDecoderConfig decoder = {});

  // True when the frame completed a sample.
  bool on_frame(const hal::CanFrame& frame);

  const std::optional<hal::HeadJointSample>& latest() const { return latest_; }
  const drivers::can::PtuDecoderStatistics& statistics() const { return decoder_.statistics(); }
  // Samples per second over the samples seen since the last restart_rate(), by their arrival; 0 with
  // fewer than two.
  double sample_rate_hz() const;
  void restart_rate();

  // One line: angles in degrees, status flags, rate, missed and refused samples by reason, last command.
  std::string state_line() const;

 private:
  drivers::can::PtuDecoder decoder_;
  std::optional<hal::HeadJointSample> latest_;
  std::uint64_t rate_samples_ = 0;
  std::int64_t rate_first_ns_ = 0;
  std::int64_t rate_last_ns_ = 0;
};

}  // namespace ravon::apps::ptu
