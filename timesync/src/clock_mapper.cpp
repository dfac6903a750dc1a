#include "timesync/clock_mapper.hpp"

#include <cmath>
#include <string>

namespace ravon::timesync {
namespace {

hal::Status refuse(const std::string& key, const std::string& why) {
  return hal::make_error(hal::ErrorCode::kConfig, "clock mapper: " + key + " " + why);
}

std::uint32_t bit(MapFlag flag) {
  return static_cast<std::uint32_t>(flag);
}

}  // namespace

hal::Status validate(const ClockMapperConfig& config) {
  const LowerEnvelopeConfig& e = config.envelope;
  if (config.transport_latency_ns < 0) return refuse("transport_latency_ns", "must not be negative");
  if (e.window_ns <= 0) return refuse("envelope.window_ns", "must be positive");
  if (e.capacity < 2) return refuse("envelope.capacity", "must be at least 2");
  if (e.merge_ns < 1) return refuse("envelope.merge_ns", "must be at least 1");
  if (e.min_hull_span_ns < 0 || e.min_hull_span_ns > e.window_ns) {
    return refuse("envelope.min_hull_span_ns", "must lie between 0 and envelope.window_ns");
  }
  if (!(e.max_abs_slope > 0 && e.max_abs_slope < 0.1))
    return refuse("envelope.max_abs_slope", "must be in (0, 0.1)");
  if (!(e.held_slope_uncertainty >= 0))
    return refuse("envelope.held_slope_uncertainty", "must not be negative");
  if (config.outlier_threshold_ns <= 0) return refuse("outlier_threshold_ns", "must be positive");
  if (config.outlier_persistence_ns <= 0) return refuse("outlier_persistence_ns", "must be positive");
  if (config.reset_threshold_ns <= 0) return refuse("reset_threshold_ns", "must be positive");
  if (config.ready_error_bound_ns <= 0) return refuse("ready_error_bound_ns", "must be positive");
  return {};
}

hal::Result<ClockMapper> ClockMapper::create(const ClockMapperConfig& config,
                                             const ClockStepSignal* step_signal) {
  if (auto valid = validate(config); !valid) return tl::unexpected(valid.error());
  return ClockMapper(config, step_signal);
}

ClockMapper::ClockMapper(const ClockMapperConfig& config, const ClockStepSignal* step_signal)
    : config_(config),
      step_signal_(step_signal),
      steps_seen_(step_signal ? step_signal->steps() : 0),
      envelope_(config.envelope) {}

hal::Status ClockMapper::check_device_time(const hal::DeviceTime& device) const {
  if (device.ticks_per_second == 0 || device.ticks_per_second > kMaxTicksPerSecond) {
    return hal::make_error(hal::ErrorCode::kInvalidData, "clock mapper: device ticks_per_second " +
                                                             std::to_string(device.ticks_per_second) +
                                                             " is outside 1.." +
                                                             std::to_string(kMaxTicksPerSecond));
  }
  if (device.counter_bits < 2 || device.counter_bits > 64) {
    return hal::make_error(
        hal::ErrorCode::kInvalidData,
        "clock mapper: device counter_bits " + std::to_string(device.counter_bits) + " is outside 2..64");
  }
  if (started_ && (device.ticks_per_second != ticks_per_second_ || device.counter_bits != counter_bits_)) {
    return hal::make_error(
        hal::ErrorCode::kInvalidData,
        "clock mapper: the device clock changed from " + std::to_string(ticks_per_second_) + " ticks/s, " +
            std::to_string(counter_bits_) + " bits to " + std::to_string(device.ticks_per_second) +
            " ticks/s, " + std::to_string(device.counter_bits) + " bits; one mapper serves one clock");
  }
  return {};
}

std::int64_t ClockMapper::device_ns(std::int64_t ticks) const {
  return ticks_to_ns(ticks, ticks_per_second_);
}

void ClockMapper::start_epoch(const hal::DeviceTime& device, const hal::HostTime& arrival) {
  if (started_) ++epoch_;
  started_ = true;
  ticks_per_second_ = device.ticks_per_second;
  counter_bits_ = device.counter_bits;
  unwrapper_.restart();
  unwrapper_.unwrap(device);
  origin_host_ns_ = arrival.ns;
  envelope_.clear(envelope_.slope(), envelope_.slope_known());
  envelope_.add(0, 0);
  learnt_in_epoch_ = 1;
  last_x_ = 0;
  outliers_since_x_.reset();
}

hal::Result<MappedTime> ClockMapper::update(const hal::DeviceTime& device, const hal::HostTime& arrival) {
  if (auto valid = check_device_time(device); !valid) return tl::unexpected(valid.error());
  ++statistics_.samples;
  if (step_signal_ != nullptr) {
    const std::uint64_t steps = step_signal_->steps();
    if (steps != steps_seen_) reanchor_pending_ = true;
    steps_seen_ = steps;
  }
  if (!started_) {
    start_epoch(device, arrival);
    return mapped(0, bit(MapFlag::kFirstSample));
  }
  if (reanchor_pending_) {
    reanchor_pending_ = false;
    ++statistics_.clock_steps;
    start_epoch(device, arrival);
    return mapped(0, bit(MapFlag::kClockStep));
  }

  const std::int64_t x = device_ns(unwrapper_.unwrap(device));
  const std::int64_t y = arrival.ns - origin_host_ns_ - x;
  const double tolerance = envelope_.error_bound(x);
  const double residual = static_cast<double>(y) - envelope_.evaluate(x);
  const bool went_back = x < last_x_;
  // Until the envelope has a few samples, a low arrival means the earlier ones were delayed, not a reset.
  const bool far_ahead = learnt_in_epoch_ >= config_.ready_min_samples &&
                         residual < -(static_cast<double>(config_.reset_threshold_ns) + tolerance);
  bool reset = went_back || far_ahead;

  const bool late = residual > static_cast<double>(config_.outlier_threshold_ns) + tolerance;
  if (!reset && late && learnt_in_epoch_ >= config_.ready_min_samples) {
    if (!outliers_since_x_) outliers_since_x_ = x;
    if (x - *outliers_since_x_ < config_.outlier_persistence_ns) {
      ++statistics_.outliers;
      last_x_ = x;
      return mapped(x, bit(MapFlag::kOutlier));
    }
    reset = true;
  }
  if (reset) {
    ++statistics_.resets;
    start_epoch(device, arrival);
    return mapped(0, bit(MapFlag::kReset));
  }

  outliers_since_x_.reset();
  envelope_.add(x, y);
  if (envelope_.slope_beyond_limit()) ++statistics_.beyond_slope_limit;
  ++learnt_in_epoch_;
  last_x_ = x;
  return mapped(x, 0);
}

hal::Result<MappedTime> ClockMapper::stamp(hal::Stamps& stamps) {
  auto result = update(stamps.device, stamps.host_arrival);
  if (result) stamps.system = result->system;
  return result;
}

hal::Result<MappedTime> ClockMapper::map(const hal::DeviceTime& device) const {
  if (auto valid = check_device_time(device); !valid) return tl::unexpected(valid.error());
  if (!started_) {
    return hal::make_error(hal::ErrorCode::kStopped,
                           "clock mapper: no sample learnt yet, nothing to map with");
  }
  CounterUnwrapper unwrapper = unwrapper_;
  return mapped(device_ns(unwrapper.unwrap(device)), 0);
}

bool ClockMapper::ready() const {
  return started_ && mapped(last_x_, 0).ready;
}

MappedTime ClockMapper::mapped(std::int64_t x, std::uint32_t flags) const {
  MappedTime out;
  const double envelope = envelope_.evaluate(x);
  out.system.ns = origin_host_ns_ + x + std::llround(envelope) - config_.transport_latency_ns;
  out.error_bound_ns = std::llround(envelope_.error_bound(x));
  out.ready =
      learnt_in_epoch_ >= config_.ready_min_samples && out.error_bound_ns <= config_.ready_error_bound_ns;
  out.flags = flags;
  out.epoch = epoch_;
  return out;
}

}  // namespace ravon::timesync
