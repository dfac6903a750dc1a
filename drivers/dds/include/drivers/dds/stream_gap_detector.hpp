#pragma once
// Finds the gaps in a received odometry stream, where a history must not interpolate across:
//  - silence: nothing received for longer than silence_limit_ns (reported when it starts, and again when
//    the stream resumes);
//  - samples lost: the DDS reader saw the writer's sequence numbers jump (best-effort loss);
//  - stamp jump: two consecutive stamps further apart than stamp_jump_limit_ns (loss the reader did not
//    see, or a source that paused), or a stamp that went back;
//  - writer changed: the samples now come from another DDS writer (the odometry node restarted; its pose
//    starts again at the identity).
// A value type with no threads and no clock of its own: the caller passes the times.
#include <cstdint>
#include <optional>

#include "hal/result.hpp"
#include "hal/time.hpp"

namespace ravon::drivers::dds {

struct StreamGapConfig {
  std::int64_t silence_limit_ns = 250'000'000;
  std::int64_t stamp_jump_limit_ns = 100'000'000;
};

hal::Status validate(const StreamGapConfig& config);

enum class GapCause : std::uint8_t { kSilence, kSamplesLost, kStampJump, kStampBackwards, kWriterChanged };
const char* to_string(GapCause cause);

struct StreamGap {
  GapCause cause = GapCause::kSilence;
  bool open = false;                           // reported during a silence: no sample after it yet
  hal::SystemTime last_before;                 // stamp of the last sample before the gap
  std::optional<hal::SystemTime> first_after;  // stamp of the first sample after it, once there is one
  hal::HostTime detected_at;
  std::uint32_t lost_samples = 0;  // as the reader counted them (kSamplesLost)
};

class StreamGapDetector {
 public:
  explicit StreamGapDetector(const StreamGapConfig& config) : config_(config) {}

  // A sample from `writer` (any id that tells writers apart). Returns the gap it ends, if any.
  std::optional<StreamGap> on_sample(hal::SystemTime stamp, hal::HostTime received, std::uint64_t writer);
  // The reader reported `count` samples lost; the next sample closes that gap.
  void on_samples_lost(std::uint32_t count) { pending_lost_ += count; }
  // No sample now; returns the silence that begins, once per silence.
  std::optional<StreamGap> on_idle(hal::HostTime now);

  bool silent() const { return silent_; }

 private:
  StreamGapConfig config_;
  std::optional<hal::SystemTime> last_stamp_;
  hal::HostTime last_received_;
  std::uint64_t last_writer_ = 0;
  std::uint32_t pending_lost_ = 0;
  bool silent_ = false;
};

}  // namespace ravon::drivers::dds
