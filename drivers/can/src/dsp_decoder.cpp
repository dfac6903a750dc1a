#include "drivers/can/dsp_decoder.hpp"

#include <cstdlib>
#include <numeric>

namespace ravon::drivers::can {
namespace {

constexpr std::int64_t kHalfTickRange = dsp::kTickModulus / 2;
constexpr std::uint32_t kHalfTimeRange = 1U << 31;

// The signed step between two wrapping 12-bit counters, in [-2048, 2047].
std::int64_t tick_step(std::uint16_t from, std::uint16_t to) {
  std::int64_t step = (static_cast<std::int64_t>(to) - from) % static_cast<std::int64_t>(dsp::kTickModulus);
  if (step >= kHalfTickRange) step -= dsp::kTickModulus;
  if (step < -kHalfTickRange) step += dsp::kTickModulus;
  return step;
}

}  // namespace

std::uint64_t DspDecoderStatistics::rejected_total() const {
  return std::accumulate(rejected.begin(), rejected.end(), std::uint64_t{0});
}

DspDecoder::DspDecoder(DspDecoderConfig config) : config_(config) {}

DspDecodeResult DspDecoder::refuse(dsp::Rejection reason) {
  ++statistics_.rejected[static_cast<std::size_t>(reason)];
  return {.sample = std::nullopt, .rejection = reason};
}

DspDecodeResult DspDecoder::refuse_sample(dsp::Rejection reason) {
  ++rejections_in_a_row_;
  return refuse(reason);
}

DspDecodeResult DspDecoder::push(const hal::CanFrame& frame) {
  if (frame.id != dsp::kWheelTicksId && frame.id != dsp::kSteeringId && frame.id != dsp::kTimeStatusId) {
    ++statistics_.foreign_frames;
    return {};
  }
  ++statistics_.frames;

  if (frame.id == dsp::kWheelTicksId) {
    const auto ticks = dsp::decode_wheel_ticks(frame);
    const bool abandoned = pending_.has_ticks;
    pending_ = {};
    if (!ticks) return refuse(ticks.error());
    pending_.has_ticks = true;
    pending_.ticks = *ticks;
    pending_.first_received = frame.received;
    if (abandoned) return refuse(dsp::Rejection::kIncompleteSample);
    return {};
  }

  if (frame.id == dsp::kSteeringId) {
    const auto steering = dsp::decode_steering(frame);
    if (!steering) {
      pending_ = {};
      return refuse(steering.error());
    }
    if (!pending_.has_ticks || pending_.has_steering || pending_.ticks.counter != steering->counter) {
      pending_ = {};
      return refuse(dsp::Rejection::kIncompleteSample);
    }
    pending_.has_steering = true;
    pending_.steering = *steering;
    return {};
  }

  const auto time_status = dsp::decode_time_status(frame);
  if (!time_status) {
    pending_ = {};
    return refuse(time_status.error());
  }
  const bool complete =
      pending_.has_ticks && pending_.has_steering && pending_.ticks.counter == time_status->counter;
  if (!complete) {
    pending_ = {};
    return refuse(dsp::Rejection::kIncompleteSample);
  }
  auto result = on_time_status(*time_status);
  pending_ = {};
  return result;
}

DspDecodeResult DspDecoder::take_baseline(const dsp::TimeStatusFrame& time_status) {
  baseline_ = Baseline{
      .raw_ticks = pending_.ticks.ticks, .counter = time_status.counter, .time_us = time_status.time_us};
  rejections_in_a_row_ = 0;
  ++statistics_.samples;
  return {.sample = make_sample(time_status), .rejection = std::nullopt};
}

DspDecodeResult DspDecoder::on_time_status(const dsp::TimeStatusFrame& time_status) {
  if (!baseline_) return take_baseline(time_status);
  if ((time_status.status & dsp::kRestarted) != 0) {
    ++statistics_.restarts;
    ++sequence_;
    return take_baseline(time_status);
  }

  const auto gap = static_cast<std::uint8_t>(time_status.counter - baseline_->counter);
  if (gap == 0) return refuse(dsp::Rejection::kDuplicateSample);

  const bool ambiguous = static_cast<std::uint64_t>(config_.max_ticks_per_sample) * gap >= kHalfTickRange;
  if (rejections_in_a_row_ >= config_.resync_after_rejections || ambiguous) {
    ++statistics_.resyncs;
    statistics_.missed_samples += gap - 1U;
    sequence_ += gap;
    return take_baseline(time_status);
  }

  const std::uint32_t time_step = time_status.time_us - baseline_->time_us;
  if (time_step == 0 || time_step >= kHalfTimeRange) return refuse_sample(dsp::Rejection::kTimeNotAdvancing);

  std::array<std::int64_t, 4> steps{};
  const auto allowed = static_cast<std::int64_t>(config_.max_ticks_per_sample) * gap;
  for (std::size_t wheel = 0; wheel < 4; ++wheel) {
    steps[wheel] = tick_step(baseline_->raw_ticks[wheel], pending_.ticks.ticks[wheel]);
    if (std::abs(steps[wheel]) > allowed) return refuse_sample(dsp::Rejection::kImpossibleTickJump);
  }

  for (std::size_t wheel = 0; wheel < 4; ++wheel) {
    const auto unwrapped = static_cast<std::int64_t>(baseline_->raw_ticks[wheel]) + steps[wheel];
    if (unwrapped < 0 || unwrapped >= static_cast<std::int64_t>(dsp::kTickModulus)) ++statistics_.tick_wraps;
    cumulative_ticks_[wheel] += steps[wheel];
  }
  if (time_status.time_us < baseline_->time_us) ++statistics_.time_wraps;
  statistics_.missed_samples += gap - 1U;
  sequence_ += gap;
  return take_baseline(time_status);
}

hal::WheelSample DspDecoder::make_sample(const dsp::TimeStatusFrame& time_status) const {
  hal::WheelSample sample;
  sample.stamps.device = hal::DeviceTime{.ticks = time_status.time_us,
                                         .ticks_per_second = dsp::kTimeTicksPerSecond,
                                         .counter_bits = dsp::kTimeBits};
  sample.stamps.host_arrival = pending_.first_received;
  sample.sequence = sequence_;
  sample.ticks = cumulative_ticks_;
  for (std::size_t wheel = 0; wheel < 4; ++wheel) {
    sample.steering_rad[wheel] = dsp::steering_from_raw(pending_.steering.steering[wheel]);
  }
  sample.status = time_status.status;
  return sample;
}

}  // namespace ravon::drivers::can
