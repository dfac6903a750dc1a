#include "drivers/dds/stream_gap_detector.hpp"

#include <string>

namespace ravon::drivers::dds {

hal::Status validate(const StreamGapConfig& config) {
  if (config.silence_limit_ns <= 0)
    return hal::make_error(hal::ErrorCode::kConfig, "silence_limit_ns must be positive, not " +
                                                        std::to_string(config.silence_limit_ns));
  if (config.stamp_jump_limit_ns <= 0)
    return hal::make_error(hal::ErrorCode::kConfig, "stamp_jump_limit_ns must be positive, not " +
                                                        std::to_string(config.stamp_jump_limit_ns));
  return {};
}

const char* to_string(GapCause cause) {
  switch (cause) {
    case GapCause::kSilence:
      return "silence";
    case GapCause::kSamplesLost:
      return "samples lost";
    case GapCause::kStampJump:
      return "stamp jump";
    case GapCause::kStampBackwards:
      return "stamp went back";
    case GapCause::kWriterChanged:
      return "writer changed";
  }
  return "unknown";
}

std::optional<StreamGap> StreamGapDetector::on_sample(hal::SystemTime stamp, hal::HostTime received,
                                                      std::uint64_t writer) {
  const std::optional<hal::SystemTime> before = last_stamp_;
  const bool was_silent = silent_;
  const bool writer_changed = before && writer != last_writer_;
  const std::uint32_t lost = pending_lost_;
  last_stamp_ = stamp;
  last_received_ = received;
  last_writer_ = writer;
  pending_lost_ = 0;
  silent_ = false;
  if (!before) return std::nullopt;

  StreamGap gap{GapCause::kSilence, false, *before, stamp, received, lost};
  const std::int64_t step_ns = stamp.ns - before->ns;
  if (writer_changed) {
    gap.cause = GapCause::kWriterChanged;
  } else if (was_silent) {
    gap.cause = GapCause::kSilence;
  } else if (lost > 0) {
    gap.cause = GapCause::kSamplesLost;
  } else if (step_ns < 0) {
    gap.cause = GapCause::kStampBackwards;
  } else if (step_ns > config_.stamp_jump_limit_ns) {
    gap.cause = GapCause::kStampJump;
  } else {
    return std::nullopt;
  }
  return gap;
}

std::optional<StreamGap> StreamGapDetector::on_idle(hal::HostTime now) {
  if (!last_stamp_ || silent_ || now.ns - last_received_.ns <= config_.silence_limit_ns) return std::nullopt;
  silent_ = true;
  return StreamGap{GapCause::kSilence, true, *last_stamp_, std::nullopt, now, 0};
}

}  // namespace ravon::drivers::dds
