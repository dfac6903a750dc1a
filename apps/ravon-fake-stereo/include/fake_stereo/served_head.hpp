#pragma once
// The pan/tilt unit that ravon-fake-stereo serves beside the encoder DSP: the simulated world's unit
// (mocks::sim::HeadMotion and HeadReporter with the world's seed and head config), in step with the served
// images until the host commands it, then as the commands drive it.
//
// Unit time is true time since the start of the cycle of served frames in which the server started; the
// unit's clock, its samples and its counters run on it without a break. Until the first command, the head
// shows the scripted profile at the time of the image served then (so it jumps back with the images when
// their cycle repeats); from the first command on, it moves on from there as commanded, and the images,
// rendered beforehand with the scripted profile, no longer match it.
#include <array>
#include <cstdint>
#include <optional>

#include "drivers/can/ptu_protocol.hpp"
#include "fake_stereo/source.hpp"
#include "hal/can.hpp"
#include "hal/result.hpp"
#include "mocks/sim/head.hpp"

namespace ravon::fake_stereo {

struct ServedHeadStatistics {
  std::uint64_t commands = 0;        // commands taken (each acknowledged, accepted or not)
  std::uint64_t refused_frames = 0;  // command frames that failed the codec's checks, unanswered
  std::uint64_t foreign_frames = 0;  // other frames the host sent
};

class ServedHead {
 public:
  // `first_ns`: the world's true time of the first served frame; `cycle_ns`: the served frames' length.
  ServedHead(std::uint64_t seed, const mocks::sim::HeadConfig& config, std::int64_t first_ns,
             std::int64_t cycle_ns);

  // The first sample taken at or after `unit_ns`, and when sample `index` is taken, in unit time.
  std::uint64_t first_index_at(std::int64_t unit_ns) const;
  std::int64_t due_ns(std::uint64_t index) const { return reporter_.measured_true_ns(index); }

  // Sample `index`'s two frames (`index` increasing from call to call), its time stamp frame carrying the
  // acknowledgement of the last command taken.
  std::array<hal::CanFrame, 2> sample(std::uint64_t index);
  // A frame the host sent, taken at sample `index`'s time: a command is applied (degrees to radians) and
  // acknowledged in the next samples; a command with an unknown mode is acknowledged as such.
  void on_host_frame(const hal::CanFrame& frame, std::uint64_t index);

  std::uint8_t command_counter() const { return command_counter_; }
  drivers::can::ptu::CommandResult command_result() const { return command_result_; }
  const ServedHeadStatistics& statistics() const { return statistics_; }

 private:
  std::int64_t motion_ns(std::int64_t unit_ns) const;
  drivers::can::ptu::CommandResult apply(const drivers::can::ptu::CommandFrame& command,
                                         std::int64_t unit_ns);

  mocks::sim::HeadMotion motion_;
  mocks::sim::HeadReporter reporter_;
  double rate_hz_;
  std::int64_t first_ns_;
  std::int64_t cycle_ns_;
  std::optional<std::int64_t> commanded_shift_ns_;  // motion time - unit time, from the first command on
  std::uint8_t command_counter_ = 0;
  drivers::can::ptu::CommandResult command_result_ = drivers::can::ptu::CommandResult::kNoCommandYet;
  ServedHeadStatistics statistics_;
};

// The simulated world's unit (--source sim, its head profile from options.head_profile) over the `frames`
// frames served from options.first_frame on.
hal::Result<ServedHead> sim_served_head(const SourceOptions& options, std::size_t frames);

}  // namespace ravon::fake_stereo
