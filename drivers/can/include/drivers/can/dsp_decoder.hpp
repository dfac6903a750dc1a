#pragma once
#include <array>
#include <cstdint>
#include <optional>

#include "drivers/can/dsp_protocol.hpp"
#include "hal/can.hpp"
#include "hal/wheels.hpp"

namespace ravon::drivers::can {

struct DspDecoderConfig {
  // The most ticks a wheel can turn between two consecutive samples; a larger step is a fault.
  std::uint32_t max_ticks_per_sample = 400;
  // After this many refused samples in a row, the next complete sample becomes a new baseline.
  std::uint32_t resync_after_rejections = 3;
};

struct DspDecoderStatistics {
  std::uint64_t frames = 0;          // frames on DSP identifiers
  std::uint64_t foreign_frames = 0;  // frames on other identifiers, left alone
  std::uint64_t samples = 0;         // wheel samples delivered
  std::uint64_t missed_samples = 0;  // counter gaps: samples the DSP sent that never arrived
  std::uint64_t tick_wraps = 0;      // 12-bit tick counter wraps, over all wheels
  std::uint64_t time_wraps = 0;      // 32-bit microsecond counter wraps
  std::uint64_t resyncs = 0;         // baselines taken again after refusals or too long a gap
  std::uint64_t restarts = 0;        // samples flagged kRestarted after the first
  std::array<std::uint64_t, dsp::kRejectionCount> rejected{};  // by dsp::Rejection

  std::uint64_t rejected_by(dsp::Rejection reason) const {
    return rejected[static_cast<std::size_t>(reason)];
  }
  std::uint64_t rejected_total() const;
};

struct DspDecodeResult {
  std::optional<hal::WheelSample> sample;   // set when this frame completed a valid sample
  std::optional<dsp::Rejection> rejection;  // set when this frame, or its sample, was refused
};

// Assembles the three frames of each DSP sample and validates the stream: counter gaps are counted
// as missed samples, tick and time wraps are unwrapped, impossible steps are refused. The wheel
// sample carries the raw DSP time (32-bit microseconds) and the host stamp of its first frame.
class DspDecoder {
 public:
  explicit DspDecoder(DspDecoderConfig config = {});

  DspDecodeResult push(const hal::CanFrame& frame);
  const DspDecoderStatistics& statistics() const { return statistics_; }

 private:
  struct Pending {
    bool has_ticks = false;
    bool has_steering = false;
    dsp::WheelTicksFrame ticks;
    dsp::SteeringFrame steering;
    hal::HostTime first_received;
  };
  struct Baseline {
    std::array<std::uint16_t, 4> raw_ticks{};
    std::uint8_t counter = 0;
    std::uint32_t time_us = 0;
  };

  DspDecodeResult refuse(dsp::Rejection reason);
  DspDecodeResult refuse_sample(dsp::Rejection reason);
  DspDecodeResult on_time_status(const dsp::TimeStatusFrame& time_status);
  DspDecodeResult take_baseline(const dsp::TimeStatusFrame& time_status);
  hal::WheelSample make_sample(const dsp::TimeStatusFrame& time_status) const;

  DspDecoderConfig config_;
  DspDecoderStatistics statistics_;
  Pending pending_;
  std::optional<Baseline> baseline_;
  std::array<std::int64_t, 4> cumulative_ticks_{};
  std::uint32_t sequence_ = 0;
  std::uint32_t rejections_in_a_row_ = 0;
};

}  // namespace ravon::drivers::can
