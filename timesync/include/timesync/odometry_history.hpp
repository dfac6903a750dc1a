#pragma once
// A ring of time-stamped odometry poses, written by one thread and looked up by time from any number of
// others. The writer can be the CAN driver's thread or a subscriber to another computer's odometry: the
// history knows nothing about its writer. The samples live in a lock-free TimeOrderedRing
// (timesync/seqlock_ring.hpp explains its memory ordering).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "hal/odometry.hpp"
#include "hal/result.hpp"
#include "timesync/lookup_status.hpp"
#include "timesync/time_ordered_ring.hpp"

namespace ravon::timesync {

struct OdometryHistoryConfig {
  std::size_t capacity = 2048;            // samples kept (about 20 s of a 100 Hz DSP)
  std::int64_t max_gap_ns = 100'000'000;  // lookups between samples further apart than this fail
};

struct Lookup {
  LookupStatus status = LookupStatus::kNotYet;  // kPose: `sample` holds the pose at t
  // kPose: interpolated on SE(2) (covariance and distance linearly), stamps.system = t; the raw stamps,
  // sequence and status are those of the nearer stored sample.
  hal::OdometrySample sample;
  std::int64_t nearest_sample_ns = 0;     // kPose: distance from t to the nearest stored sample
  std::optional<hal::SystemTime> newest;  // the newest stored sample's time, when there is one
};

class OdometryHistory {
 public:
  static hal::Result<std::unique_ptr<OdometryHistory>> create(const OdometryHistoryConfig& config);

  // Writer only. Samples are kept by stamps.system (the mapped time), which must be set and increase
  // strictly; a pose or covariance that is not finite is refused.
  hal::Status push(const hal::OdometrySample& sample);

  // Any thread, never blocks the writer.
  Lookup lookup(hal::SystemTime t) const;
  std::optional<hal::OdometrySample> newest() const { return ring_.newest(); }
  std::uint64_t pushed() const { return ring_.pushed(); }
  const OdometryHistoryConfig& config() const { return config_; }

 private:
  explicit OdometryHistory(const OdometryHistoryConfig& config);

  OdometryHistoryConfig config_;
  TimeOrderedRing<hal::OdometrySample> ring_;
};

}  // namespace ravon::timesync
