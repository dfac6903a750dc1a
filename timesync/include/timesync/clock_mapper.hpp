#pragma once
// Maps one device's clock (camera ticks, DSP ticks) onto system time from (device time, host arrival) pairs.
//
// The estimator is the windowed lower envelope of Zhang, Liu and Xia (LowerEnvelope). On top of it the mapper
// unwraps the counter, rejects outliers, detects device resets and system-clock steps, and reports an error
// bound and a ready flag. Mapped time = envelope - transport_latency_ns: the constant part of the transport
// latency cannot be seen from one-way stamps, so it is configured (calibrated once per device and link,
// e.g. from a host-timed light flash seen by the camera), never estimated.
//
// A re-initialisation (device reset, persistent outliers, system-clock step) keeps the skew learnt so far:
// only the offset is learnt again, which takes a few samples (ravon-clock-eval scores the recovery).
//
// Threads: a mapper belongs to one thread (the driver's). Only the ClockStepSignal it follows is shared.
#include <cstdint>
#include <optional>

#include "hal/result.hpp"
#include "hal/time.hpp"
#include "timesync/clock_step_signal.hpp"
#include "timesync/counter_unwrapper.hpp"
#include "timesync/lower_envelope.hpp"

namespace ravon::timesync {

struct ClockMapperConfig {
  std::int64_t transport_latency_ns = 0;  // constant part of (arrival - sampling), calibrated per device
  // The estimator, with the largest skew it accepts (envelope.max_abs_slope, 500 ppm by default).
  LowerEnvelopeConfig envelope;
  // An arrival this much later than the envelope predicts is an outlier: mapped, but not learnt from.
  std::int64_t outlier_threshold_ns = 10'000'000;
  // Outliers without a break for this long (device time) mean the relation changed: re-initialise.
  std::int64_t outlier_persistence_ns = 2'000'000'000;
  // A device clock ahead of what its arrival allows by more than this (plus the skew bound over the time
  // since the last sample), or a device clock that went back, is a device reset.
  std::int64_t reset_threshold_ns = 20'000'000;
  // Ready once this many samples were learnt since the last re-initialisation and the bound is below this.
  std::size_t ready_min_samples = 10;
  std::int64_t ready_error_bound_ns = 1'000'000;
};

// A refused value, named, or success.
hal::Status validate(const ClockMapperConfig& config);

enum class MapFlag : std::uint32_t {
  kFirstSample = 1u << 0,  // the first sample of the mapper's life
  kReset = 1u << 1,        // the device clock was found reset (rebooted); the mapper re-initialised
  kOutlier = 1u << 2,      // the arrival was rejected as an outlier (the sample was still mapped)
  kClockStep = 1u << 3,    // the system clock stepped; the mapper re-anchored
};

struct MappedTime {
  hal::SystemTime system;
  std::int64_t error_bound_ns = 0;  // estimated |mapped - truth|
  bool ready = false;
  std::uint32_t flags = 0;
  std::uint32_t epoch = 0;  // counts re-initialisations (resets, persistent outliers, clock steps)

  bool has(MapFlag flag) const { return (flags & static_cast<std::uint32_t>(flag)) != 0; }
};

struct ClockMapperStatistics {
  std::uint64_t samples = 0;
  std::uint64_t outliers = 0;
  std::uint64_t resets = 0;
  std::uint64_t clock_steps = 0;
  // Samples learnt while the window's skew lay beyond envelope.max_abs_slope: mapped with a growing error.
  std::uint64_t beyond_slope_limit = 0;
};

class ClockMapper {
 public:
  // `step_signal`, if given, must outlive the mapper; each raise re-anchors the mapper at its next update.
  static hal::Result<ClockMapper> create(const ClockMapperConfig& config,
                                         const ClockStepSignal* step_signal = nullptr);

  // Learns from one (device time, host arrival) pair and maps its device time.
  hal::Result<MappedTime> update(const hal::DeviceTime& device, const hal::HostTime& arrival);
  // The same, writing the mapped time into stamps.system.
  hal::Result<MappedTime> stamp(hal::Stamps& stamps);
  // Maps a device time without learning from it (a stamp with no meaningful arrival time).
  hal::Result<MappedTime> map(const hal::DeviceTime& device) const;
  // Re-initialise on the next update, as after a system-clock step (the held skew is kept).
  void reanchor() { reanchor_pending_ = true; }

  bool ready() const;
  const ClockMapperStatistics& statistics() const { return statistics_; }
  const ClockMapperConfig& config() const { return config_; }

 private:
  ClockMapper(const ClockMapperConfig& config, const ClockStepSignal* step_signal);
  hal::Status check_device_time(const hal::DeviceTime& device) const;
  void start_epoch(const hal::DeviceTime& device, const hal::HostTime& arrival);
  std::int64_t device_ns(std::int64_t ticks) const;
  MappedTime mapped(std::int64_t x, std::uint32_t flags) const;

  ClockMapperConfig config_;
  const ClockStepSignal* step_signal_;
  std::uint64_t steps_seen_ = 0;
  bool reanchor_pending_ = false;
  bool started_ = false;
  CounterUnwrapper unwrapper_;
  LowerEnvelope envelope_;
  std::uint64_t ticks_per_second_ = 0;
  std::uint8_t counter_bits_ = 0;
  std::int64_t origin_host_ns_ = 0;
  std::int64_t last_x_ = 0;
  std::optional<std::int64_t> outliers_since_x_;
  std::size_t learnt_in_epoch_ = 0;
  std::uint32_t epoch_ = 0;
  ClockMapperStatistics statistics_;
};

}  // namespace ravon::timesync
