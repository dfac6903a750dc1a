#include "drivers/can/ptu_decoder.hpp"

#include <cstdlib>
#include <numeric>

namespace ravon::drivers::can {
namespace {

constexpr double kJumpToleranceDeg = 0.05;
constexpr std::int64_t kRestartStepBackUs = 1'000'000;

}  // namespace

std::uint64_t PtuDecoderStatistics::rejected_total() const {
  return std::accumulate(rejected.begin(), rejected.end(), std::uint64_t{0});
}

PtuDecoder::PtuDecoder(PtuDecoderConfig config) : config_(config) {}

PtuDecodeResult PtuDecoder::refuse(ptu::Rejection reason) {
  ++statistics_.rejected[static_cast<std::size_t>(reason)];
  return {.sample = std::nullopt, .rejection = reason};
}

PtuDecodeResult PtuDecoder::refuse_sample(ptu::Rejection reason) {
  ++rejections_in_a_row_;
  return refuse(reason);
}

PtuDecodeResult PtuDecoder::push(const hal::CanFrame& frame) {
  if (frame.id != ptu::kJointAnglesId && frame.id != ptu::kTimeStampId) {
    ++statistics_.foreign_frames;
    return {};
  }
  ++statistics_.frames;
  return frame.id == ptu::kJointAnglesId ? on_joint_angles(frame) : on_time_stamp(frame);
}

PtuDecodeResult PtuDecoder::on_joint_angles(const hal::CanFrame& frame) {
  const auto angles = ptu::decode_joint_angles(frame);
  const bool abandoned = pending_.has_angles;
  pending_ = {};
  if (!angles) return refuse(angles.error());
  pending_ = {.has_angles = true, .angles = *angles, .first_received = frame.received};
  if (abandoned) return refuse(ptu::Rejection::kIncompleteSample);
  return {};
}

PtuDecodeResult PtuDecoder::on_time_stamp(const hal::CanFrame& frame) {
  const auto time_stamp = ptu::decode_time_stamp(frame);
  if (!time_stamp) {
    pending_ = {};
    return refuse(time_stamp.error());
  }
  statistics_.last_command_counter = time_stamp->command_counter;
  statistics_.last_command_result = time_stamp->command_result;
  if (!pending_.has_angles || pending_.angles.counter != time_stamp->counter) {
    pending_ = {};
    return refuse(ptu::Rejection::kIncompleteSample);
  }
  auto result = on_sample(*time_stamp);
  pending_ = {};
  return result;
}

PtuDecodeResult PtuDecoder::take_baseline(const ptu::TimeStampFrame& time_stamp) {
  baseline_ = Baseline{.angles = pending_.angles, .time_us = time_stamp.time_us};
  rejections_in_a_row_ = 0;
  ++statistics_.samples;
  return {.sample = make_sample(time_stamp), .rejection = std::nullopt};
}

PtuDecodeResult PtuDecoder::on_sample(const ptu::TimeStampFrame& time_stamp) {
  if (!baseline_) return take_baseline(time_stamp);

  const auto gap = static_cast<std::uint8_t>(time_stamp.counter - baseline_->angles.counter);
  const std::uint32_t time_step = time_stamp.time_us - baseline_->time_us;
  const auto signed_time_step = static_cast<std::int32_t>(time_step);
  const bool flagged = (pending_.angles.status & ptu::kRestarted) != 0;
  const bool clock_started_again = signed_time_step < -kRestartStepBackUs && gap != 1;
  if (flagged || clock_started_again) {
    ++statistics_.restarts;
    ++sequence_;
    return take_baseline(time_stamp);
  }

  if (gap == 0) return refuse(ptu::Rejection::kDuplicateSample);

  if (rejections_in_a_row_ >= config_.resync_after_rejections) {
    ++statistics_.resyncs;
    statistics_.missed_samples += gap - 1U;
    sequence_ += gap;
    return take_baseline(time_stamp);
  }

  if (signed_time_step <= 0) return refuse_sample(ptu::Rejection::kTimeNotAdvancing);
  if (moved_too_fast(time_step)) return refuse_sample(ptu::Rejection::kImpossibleJump);

  if (time_stamp.time_us < baseline_->time_us) ++statistics_.time_wraps;
  statistics_.missed_samples += gap - 1U;
  sequence_ += gap;
  return take_baseline(time_stamp);
}

bool PtuDecoder::moved_too_fast(std::uint32_t elapsed_us) const {
  const double elapsed_s = static_cast<double>(elapsed_us) / static_cast<double>(ptu::kTimeTicksPerSecond);
  const double allowed_deg = config_.max_joint_rate_deg_per_s * elapsed_s + kJumpToleranceDeg;
  const auto step_deg = [](std::int16_t from, std::int16_t to) {
    return std::abs(to - from) * ptu::kDegreesPerBit;
  };
  return step_deg(baseline_->angles.pan, pending_.angles.pan) > allowed_deg ||
         step_deg(baseline_->angles.tilt, pending_.angles.tilt) > allowed_deg;
}

hal::HeadJointSample PtuDecoder::make_sample(const ptu::TimeStampFrame& time_stamp) const {
  hal::HeadJointSample sample;
  sample.stamps.device = hal::DeviceTime{.ticks = time_stamp.time_us,
                                         .ticks_per_second = ptu::kTimeTicksPerSecond,
                                         .counter_bits = ptu::kTimeBits};
  sample.stamps.host_arrival = pending_.first_received;
  sample.sequence = sequence_;
  sample.pan_rad = ptu::radians_from_raw(pending_.angles.pan);
  sample.tilt_rad = ptu::radians_from_raw(pending_.angles.tilt);
  sample.status = pending_.angles.status;
  return sample;
}

}  // namespace ravon::drivers::can
