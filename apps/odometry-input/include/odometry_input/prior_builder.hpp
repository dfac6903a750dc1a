#pragma once
// The wheel-odometry prior for one frame (DESIGN.md step 5): the vehicle's motion between the previous and
// the current frame's system time from the history, as vo::OdometryDelta and, through the camera-to-vehicle
// extrinsics and the rig's OdometryUncertainty, as the vo::MotionPrior that StereoOdometry::step takes.
// Where there is none, it says why, and the frame goes vision-only, flagged:
//  - kNoOdometry: the rig has no odometry;
//  - kFirstFrame: there is no previous frame;
//  - kNotYet: the current frame is newer than the newest sample, by less than silent_after_ns (a live
//    pipeline may wait for it: OdometryFeed::wait_for);
//  - kSilent: ... by more than silent_after_ns ("odometry silent for 2 s");
//  - kGap: a gap lies between the two frames (a silence, lost samples, a restarted node), or the history
//    cannot interpolate at one of them;
//  - kTooOld: the samples around the previous frame were evicted, or the nearest sample to a frame is
//    further from it than max_sample_age_ns;
//  - kNoHeadPose: cameras on a moving head whose pose at this frame or at the previous one is unknown
//    (set by the caller, which looks the head up: HeadExtrinsics).
// Any thread; no heap allocation per frame.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "drivers/can/wheel_odometry.hpp"
#include "hal/time.hpp"
#include "odometry_input/odometry_feed.hpp"
#include "timesync/odometry_history.hpp"
#include "vo/motion_prior.hpp"
#include "vo/odometry_delta.hpp"

namespace ravon::odometry_input {

enum class NoPrior { kNone, kNoOdometry, kFirstFrame, kNotYet, kSilent, kGap, kTooOld, kNoHeadPose };
const char* to_string(NoPrior reason);

struct PriorConfig {
  std::int64_t silent_after_ns = 2'000'000'000;
  std::int64_t max_sample_age_ns = 100'000'000;
  // The delta's covariance: the kinematics' own noise model for the step driven (the difference of the
  // accumulated covariances would also carry the growth of the absolute position's uncertainty).
  drivers::can::OdometryNoise noise;
  vo::OdometryUncertainty uncertainty;  // rig: filter.odometry_uncertainty
};

struct FramePrior {
  NoPrior reason = NoPrior::kNoOdometry;  // kNone exactly when delta and prior are set
  std::optional<vo::OdometryDelta> delta;
  std::optional<vo::MotionPrior> prior;
  // kSilent and kNotYet: how far the current frame is past the newest sample; kGap: the gap's cause.
  std::int64_t behind_ns = 0;
  const char* gap_cause = "";

  bool vision_only() const { return reason != NoPrior::kNone; }
};

// The delta between two looked-up poses (kPose both), in the vehicle frame at `from`.
vo::OdometryDelta odometry_delta(const timesync::Lookup& from, const timesync::Lookup& to,
                                 std::int64_t interval_ns, const drivers::can::OdometryNoise& noise = {});

class PriorBuilder {
 public:
  // `feed` (may be null: no odometry configured) must outlive the builder. vehicle_from_camera maps points
  // of the rectified left camera into the vehicle frame (StereoOdometry::vehicle_from_camera()).
  PriorBuilder(const OdometryFeed* feed, const Eigen::Isometry3d& vehicle_from_camera,
               const PriorConfig& config = {});
  // Only a history (no gap records: gaps show only as the history's own max_gap_ns), e.g. a replay.
  PriorBuilder(const timesync::OdometryHistory* history, const Eigen::Isometry3d& vehicle_from_camera,
               const PriorConfig& config = {});

  // The prior from the frame at `previous` to the frame at `current` (system times).
  FramePrior build(std::optional<hal::SystemTime> previous, hal::SystemTime current) const;
  // The same for cameras on a moving head: the rectified left camera's extrinsics at `previous` and at
  // `current` (StereoOdometry::rectified_extrinsics of each frame's head pose) instead of the fixed ones.
  FramePrior build(std::optional<hal::SystemTime> previous, hal::SystemTime current,
                   const Eigen::Isometry3d& vehicle_from_camera_before,
                   const Eigen::Isometry3d& vehicle_from_camera_now) const;

  const PriorConfig& config() const { return config_; }

 private:
  // The delta alone (prior.prior unset), or why there is none.
  FramePrior delta(std::optional<hal::SystemTime> previous, hal::SystemTime current) const;

  const OdometryFeed* feed_ = nullptr;
  const timesync::OdometryHistory* history_ = nullptr;
  Eigen::Isometry3d vehicle_from_camera_;
  PriorConfig config_;
};

}  // namespace ravon::odometry_input
