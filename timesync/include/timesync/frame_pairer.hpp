#pragma once
// Pairs each rectified stereo frame, by its system time, with the odometry poses at that time and at the
// previous frame's time, and so with the odometry delta that vo takes (as plain values: no vo types here).
//
// Threads: poll() never blocks, so it may even run on the camera thread; the pipeline's pairing thread calls
// it again for the same frame until it stops answering kPending. wait() is that loop, for a pairing thread
// only. The bounded wait is measured from the frame's own time: a frame gives up at frame_time + max_wait_ns
// ("the pose still in flight has time to arrive", DESIGN.md step 9). Frames are paired in order, one at a
// time.
#include <atomic>
#include <cstdint>
#include <optional>

#include "hal/time.hpp"
#include "timesync/odometry_history.hpp"
#include "timesync/se2.hpp"
#include "timesync/system_clock.hpp"

namespace ravon::timesync {

struct FramePairerConfig {
  std::int64_t max_wait_ns = 50'000'000;
  std::int64_t poll_interval_ns = 1'000'000;  // wait()'s sleep between polls
};

enum class PairingStatus {
  kPaired,      // `delta` holds the odometry
  kPending,     // the odometry at the frame time has not arrived and the deadline has not passed: poll again
  kVisionOnly,  // no usable odometry for this frame: it goes on vision-only (flags say why)
};

enum class PairingFlag : std::uint32_t {
  kLate = 1u << 0,            // paired, but only after at least one kPending
  kMissing = 1u << 1,         // no odometry at the frame time by the deadline
  kGap = 1u << 2,             // the odometry around the frame time (or the previous frame time) has a gap
  kTooOld = 1u << 3,          // the odometry around the frame time (or the previous one) was evicted
  kFirstFrame = 1u << 4,      // no previous frame: delta is the identity
  kPreviousCached = 1u << 5,  // the previous pose came from the previous pairing, not a fresh lookup
};

struct OdometryDelta {
  hal::SystemTime previous_time;
  hal::SystemTime current_time;
  hal::Pose2 previous;  // odom_from_vehicle at previous_time
  hal::Pose2 current;   // odom_from_vehicle at current_time
  hal::Pose2 delta;     // previous^-1 * current: the motion in the previous vehicle frame
  Covariance3 delta_covariance{};
  std::int64_t odometry_age_ns = 0;  // from the frame time to the nearest real odometry sample
};

struct PairingResult {
  PairingStatus status = PairingStatus::kPending;
  std::uint32_t flags = 0;
  OdometryDelta delta;  // kPaired only

  bool has(PairingFlag flag) const { return (flags & static_cast<std::uint32_t>(flag)) != 0; }
};

struct PairingStatistics {
  std::atomic<std::uint64_t> frames{0};  // frames resolved (paired or vision-only)
  std::atomic<std::uint64_t> paired{0};
  std::atomic<std::uint64_t> late{0};
  std::atomic<std::uint64_t> missing{0};
  std::atomic<std::uint64_t> gap{0};
  std::atomic<std::uint64_t> too_old{0};
};

class FramePairer {
 public:
  FramePairer(const OdometryHistory& history, const FramePairerConfig& config);

  // Never blocks. `now` is the current system time.
  PairingResult poll(hal::SystemTime frame_time, hal::SystemTime now);
  // Polls, sleeping poll_interval_ns between tries, until the frame is resolved. Pairing thread only.
  PairingResult wait(hal::SystemTime frame_time);

  // Readable from any thread.
  const PairingStatistics& statistics() const { return statistics_; }

 private:
  PairingResult resolve(PairingResult result, hal::SystemTime frame_time,
                        std::optional<hal::OdometrySample> pose);

  const OdometryHistory& history_;
  FramePairerConfig config_;
  std::optional<hal::SystemTime> pending_frame_;
  std::optional<hal::SystemTime> previous_frame_;
  std::optional<hal::OdometrySample> previous_pose_;
  PairingStatistics statistics_;
};

}  // namespace ravon::timesync
