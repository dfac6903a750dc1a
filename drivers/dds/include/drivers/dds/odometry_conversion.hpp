#pragma once
// hal::OdometrySample <-> nav_msgs/Odometry.
//
// - Stamp: header.stamp is the sample's mapped system time (stamps.system, DESIGN.md step 9). Before the
//   DSP clock mapper is ready a sample has none, and its host arrival time goes out instead: also system
//   time, but late by the CAN and driver latency. The odometry node's TimeHealth ("dsp") says which holds.
// - Frames: header.frame_id is the odometry frame, child_frame_id the vehicle (REP 105: odom, base_link).
// - Pose: the SE(2) pose in the plane z = 0; the orientation is the quaternion of the yaw.
// - Covariance: ROS 2 orders the 6x6 as (x, y, z, rot x, rot y, rot z), row-major; (x, y, yaw) fills rows
//   and columns 0, 1 and 5. z, roll and pitch are not measured: their variance is kUnobservedVariance and
//   their correlations 0. The (x, y, yaw) block goes out exactly symmetric (the kinematics' propagation
//   leaves it asymmetric at rounding level) with its variances at least kMinPoseVariance (the first pose's
//   is zero), since a ROS 2 filter refuses or divides by what is not symmetric positive.
// - Twist: in the child frame, the finite difference to the sample before (OdometryPublisher). Its
//   covariance (forward, left, yaw rate) fills rows and columns 0, 1 and 5 like the pose's; linear z and
//   the roll and pitch rates get kUnobservedVariance. A twist without one (the first sample) has
//   kUnobservedVariance on the whole diagonal.
// - Not carried (nav_msgs/Odometry has no field for them): the DSP's tick stamp, its sequence number,
//   distance_m and the status flags. A received sample has device time 0, its own receive count as
//   sequence, distance_m accumulated from the received poses, and status 0.
#include <array>
#include <optional>
#include <string>

#include "drivers/dds/message_types.hpp"
#include "hal/odometry.hpp"
#include "hal/result.hpp"

namespace ravon::drivers::dds {

inline constexpr double kUnobservedVariance = 1e6;  // m^2 or rad^2: "not measured"
inline constexpr double kMinPoseVariance = 1e-9;    // m^2 or rad^2: a pose exact by definition

struct FrameIds {
  std::string frame = "odom";
  std::string child = "base_link";
};

// Velocity of the vehicle in its own frame (x forward, y left, yaw counter-clockwise).
struct PlanarTwist {
  double forward_mps = 0;
  double left_mps = 0;
  double yaw_rate_rps = 0;
  // Of (forward, left, yaw rate), row-major; absent: not known.
  std::optional<std::array<double, 9>> covariance;
};

std::array<double, 36> ros_covariance_from_planar(const std::array<double, 9>& xy_yaw);
std::array<double, 9> planar_covariance_from_ros(const double (&ros)[36]);

hal::SystemTime publication_stamp(const hal::Stamps& stamps);

// Fills `out`; its strings point into `frames`, which must outlive `out`'s use (a write).
void to_ros_odometry(const hal::OdometrySample& sample, const PlanarTwist& twist, const FrameIds& frames,
                     OdometryMsg& out);

// The planar sample in `message`; kInvalidData when a value is not finite, the orientation is not a unit
// quaternion about z, or the covariance has a negative variance. stamps.system is header.stamp,
// stamps.host_arrival is `received`.
hal::Result<hal::OdometrySample> from_ros_odometry(const OdometryMsg& message, hal::HostTime received);

}  // namespace ravon::drivers::dds
