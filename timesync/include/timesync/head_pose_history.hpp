#pragma once
// A ring of time-stamped pan/tilt joint samples, written by the unit's driver thread and looked up by time
// from any number of others, so that each camera frame gets the camera's extrinsics at its exposure's
// mid-time. The samples live in a lock-free TimeOrderedRing (timesync/seqlock_ring.hpp explains its
// memory ordering).
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "hal/head.hpp"
#include "hal/pan_tilt_chain.hpp"
#include "hal/result.hpp"
#include "timesync/lookup_status.hpp"
#include "timesync/time_ordered_ring.hpp"

namespace ravon::timesync {

struct HeadPoseHistoryConfig {
  std::size_t capacity = 2048;           // samples kept (about 20 s of a 100 Hz unit)
  std::int64_t max_gap_ns = 50'000'000;  // five missed samples of a 100 Hz unit: lookups across fail
};

struct HeadLookup {
  LookupStatus status = LookupStatus::kNotYet;  // kPose: `sample` holds the joint angles at t
  // kPose: the angles linearly interpolated (as angles, not as rotations: the unit reports them unwrapped,
  // so there is no +-180 degree seam to handle), stamps.system = t; the raw stamps, sequence and status
  // are those of the nearer stored sample.
  hal::HeadJointSample sample;
  std::int64_t nearest_sample_ns = 0;     // kPose: distance from t to the nearest stored sample
  std::optional<hal::SystemTime> newest;  // the newest stored sample's time, when there is one
};

class HeadPoseHistory {
 public:
  static hal::Result<std::unique_ptr<HeadPoseHistory>> create(const HeadPoseHistoryConfig& config);

  // Writer only. Samples are kept by stamps.system (the mapped time), which must be set and increase
  // strictly; an angle that is not finite is refused.
  hal::Status push(const hal::HeadJointSample& sample);

  // Any thread, never blocks the writer.
  HeadLookup lookup(hal::SystemTime t) const;
  // The naive alternative to lookup(), kept to measure it against: the newest sample at or before t, as
  // stored (no interpolation, no gap check; past the newest sample, the newest). It lags the head's motion
  // by up to one sample period, which shows up as drift while the head moves. nullopt when t is older than
  // every kept sample (or the history is empty).
  std::optional<hal::HeadJointSample> last_before(hal::SystemTime t) const;
  std::optional<hal::HeadJointSample> newest() const { return ring_.newest(); }
  std::uint64_t pushed() const { return ring_.pushed(); }
  const HeadPoseHistoryConfig& config() const { return config_; }

 private:
  explicit HeadPoseHistory(const HeadPoseHistoryConfig& config);

  HeadPoseHistoryConfig config_;
  TimeOrderedRing<hal::HeadJointSample> ring_;
};

// The camera's extrinsics for a lookup's joint angles (timesync/head_kinematics.hpp); nullopt unless
// joints.status is kPose.
std::optional<Eigen::Isometry3d> vehicle_from_camera(const hal::PanTiltChain& chain,
                                                     const HeadLookup& joints);

}  // namespace ravon::timesync
