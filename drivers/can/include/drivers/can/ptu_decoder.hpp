#pragma once
#include <array>
#include <cstdint>
#include <optional>

#include "drivers/can/ptu_protocol.hpp"
#include "hal/can.hpp"
#include "hal/head.hpp"

namespace ravon::drivers::can {

struct PtuDecoderConfig {
  // The fastest a joint can turn. A step larger than this rate times the time between the two samples,
  // plus 0.05 degree for quantisation and sensor noise, is a fault.
  double max_joint_rate_deg_per_s = 120.0;
  // After this many refused samples in a row, the next complete sample becomes a new baseline.
  std::uint32_t resync_after_rejections = 3;
};

struct PtuDecoderStatistics {
  std::uint64_t frames = 0;          // frames on the unit's two sample identifiers
  std::uint64_t foreign_frames = 0;  // frames on other identifiers (its own commands included), left alone
  std::uint64_t samples = 0;         // joint samples delivered
  std::uint64_t missed_samples = 0;  // counter gaps: samples the unit sent that never arrived
  std::uint64_t time_wraps = 0;      // 32-bit microsecond counter wraps
  std::uint64_t resyncs = 0;         // baselines taken again after refusals
  std::uint64_t restarts = 0;        // restarts of the unit after the first sample (see PtuDecoder)
  std::array<std::uint64_t, ptu::kRejectionCount> rejected{};  // by ptu::Rejection
  // The acknowledgement in the latest time stamp frame that passed the frame checks, whether or not its
  // sample was delivered: a lost angles frame does not hide the answer to a command.
  std::uint8_t last_command_counter = 0;
  ptu::CommandResult last_command_result = ptu::CommandResult::kNoCommandYet;

  std::uint64_t rejected_by(ptu::Rejection reason) const {
    return rejected[static_cast<std::size_t>(reason)];
  }
  std::uint64_t rejected_total() const;
};

struct PtuDecodeResult {
  std::optional<hal::HeadJointSample> sample;  // set when this frame completed a valid sample
  std::optional<ptu::Rejection> rejection;     // set when this frame, or its sample, was refused
};

// Assembles the two frames of each pan/tilt unit sample and validates the stream: counter gaps are
// counted as missed samples, time stamp wraps are counted, joint steps faster than the unit can turn are
// refused. The sample carries the raw unit time (32-bit microseconds) and the host stamp of its first
// frame.
//
// A restart of the unit takes a new baseline without a refusal, never with the first sample. It is
// recognised either way:
//  - by the kRestarted flag;
//  - when that flagged sample was lost: by a time stamp more than a second behind the baseline's together
//    with a counter that is not the next one. A running clock never steps back that far, a restarted one
//    starts again from zero. With the next counter, a step back is refused as kTimeNotAdvancing.
class PtuDecoder {
 public:
  explicit PtuDecoder(PtuDecoderConfig config = {});

  PtuDecodeResult push(const hal::CanFrame& frame);
  const PtuDecoderStatistics& statistics() const { return statistics_; }

 private:
  struct Pending {
    bool has_angles = false;
    ptu::JointAnglesFrame angles;
    hal::HostTime first_received;
  };
  struct Baseline {
    ptu::JointAnglesFrame angles;
    std::uint32_t time_us = 0;
  };

  PtuDecodeResult refuse(ptu::Rejection reason);
  PtuDecodeResult refuse_sample(ptu::Rejection reason);
  PtuDecodeResult on_joint_angles(const hal::CanFrame& frame);
  PtuDecodeResult on_time_stamp(const hal::CanFrame& frame);
  PtuDecodeResult on_sample(const ptu::TimeStampFrame& time_stamp);
  PtuDecodeResult take_baseline(const ptu::TimeStampFrame& time_stamp);
  bool moved_too_fast(std::uint32_t elapsed_us) const;
  hal::HeadJointSample make_sample(const ptu::TimeStampFrame& time_stamp) const;

  PtuDecoderConfig config_;
  PtuDecoderStatistics statistics_;
  Pending pending_;
  std::optional<Baseline> baseline_;
  std::uint32_t sequence_ = 0;
  std::uint32_t rejections_in_a_row_ = 0;
};

}  // namespace ravon::drivers::can
