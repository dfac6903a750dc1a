#include "odometry_input/head_extrinsics.hpp"

#include "timesync/head_kinematics.hpp"

namespace ravon::odometry_input {

const char* to_string(HeadTiming timing) {
  switch (timing) {
    case HeadTiming::kInterpolate:
      return "interpolate";
    case HeadTiming::kLastBefore:
      return "last_before";
  }
  return "?";
}

HeadExtrinsics::HeadExtrinsics(const timesync::HeadPoseHistory* history, const hal::PanTiltChain& chain,
                               HeadTiming timing)
    : history_(history), chain_(chain), timing_(timing) {}

FrameHead HeadExtrinsics::of(timesync::LookupStatus status, const hal::HeadJointSample& sample) const {
  FrameHead head;
  head.status = status;
  head.pan_rad = sample.pan_rad;
  head.tilt_rad = sample.tilt_rad;
  head.vehicle_from_camera = timesync::vehicle_from_camera(chain_, sample.pan_rad, sample.tilt_rad);
  return head;
}

FrameHead HeadExtrinsics::at(hal::SystemTime t) const {
  if (timing_ == HeadTiming::kLastBefore) {
    if (const auto sample = history_->last_before(t)) return of(timesync::LookupStatus::kPose, *sample);
    FrameHead head;
    head.status = history_->newest() ? timesync::LookupStatus::kTooOld : timesync::LookupStatus::kNotYet;
    return head;
  }
  const timesync::HeadLookup lookup = history_->lookup(t);
  if (lookup.status != timesync::LookupStatus::kPose) {
    FrameHead head;
    head.status = lookup.status;
    return head;
  }
  return of(lookup.status, lookup.sample);
}

FrameHead HeadExtrinsics::best_guess(hal::SystemTime t) const {
  FrameHead guess = at(t);
  if (guess.known()) return guess;
  const timesync::LookupStatus status = guess.status;
  if (const auto sample = history_->last_before(t)) return of(status, *sample);
  return of(status, hal::HeadJointSample{});
}

}  // namespace ravon::odometry_input
