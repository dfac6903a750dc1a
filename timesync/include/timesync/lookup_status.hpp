#pragma once
// The answers of a lookup by time in a history of samples (odometry, camera head joints).

namespace ravon::timesync {

enum class LookupStatus {
  kPose,    // the lookup holds the value at t
  kNotYet,  // t is newer than the newest sample (or the history is empty)
  kTooOld,  // the samples around t were evicted
  kGap,     // the samples around t are further apart than max_gap_ns
};

const char* to_string(LookupStatus status);

}  // namespace ravon::timesync
