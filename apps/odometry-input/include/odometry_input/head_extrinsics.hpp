#pragma once
// The extrinsics of a frame taken by cameras on a pan/tilt unit: the raw left camera's pose on the vehicle
// at the exposure's mid-time, from the head pose history and the rig's kinematic chain, or why there is
// none (timesync::LookupStatus). StereoOdometry::step takes it as `head`; rectified_extrinsics() of it is
// what PriorBuilder takes. Any thread; no heap allocation.
#include <Eigen/Geometry>

#include "hal/pan_tilt_chain.hpp"
#include "hal/time.hpp"
#include "timesync/head_pose_history.hpp"
#include "timesync/lookup_status.hpp"

namespace ravon::odometry_input {

enum class HeadTiming {
  kInterpolate,  // the joint angles interpolated at the mid-time (HeadPoseHistory::lookup)
  // The unit's newest sample at or before the mid-time, as it came (HeadPoseHistory::last_before): the
  // naive misuse, which lags the head by up to one sample period. Kept to measure what it costs.
  kLastBefore,
};
const char* to_string(HeadTiming timing);

struct FrameHead {
  timesync::LookupStatus status = timesync::LookupStatus::kNotYet;        // kPose: the fields below hold
  Eigen::Isometry3d vehicle_from_camera = Eigen::Isometry3d::Identity();  // the raw left camera
  double pan_rad = 0;
  double tilt_rad = 0;

  bool known() const { return status == timesync::LookupStatus::kPose; }
};

class HeadExtrinsics {
 public:
  // `history` must outlive this; `chain` must pass timesync::validate.
  HeadExtrinsics(const timesync::HeadPoseHistory* history, const hal::PanTiltChain& chain,
                 HeadTiming timing = HeadTiming::kInterpolate);

  // The head at the exposure's mid-time `t` (system time).
  FrameHead at(hal::SystemTime t) const;
  // Where at(t) has no answer, a guess for a frame that must still be placed on the vehicle (status
  // unchanged, not kPose): the unit's newest sample before t, or the chain at zero angles without one.
  FrameHead best_guess(hal::SystemTime t) const;

  const hal::PanTiltChain& chain() const { return chain_; }
  HeadTiming timing() const { return timing_; }

 private:
  FrameHead of(timesync::LookupStatus status, const hal::HeadJointSample& sample) const;

  const timesync::HeadPoseHistory* history_;
  hal::PanTiltChain chain_;
  HeadTiming timing_;
};

}  // namespace ravon::odometry_input
