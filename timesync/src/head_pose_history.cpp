#include "timesync/head_pose_history.hpp"

#include <cmath>
#include <string>

#include "timesync/head_kinematics.hpp"

namespace ravon::timesync {
namespace {

constexpr const char* kHeadOwner = "head pose history";

hal::Status check_angles_finite(const hal::HeadJointSample& sample) {
  if (std::isfinite(sample.pan_rad) && std::isfinite(sample.tilt_rad)) return {};
  return hal::make_error(hal::ErrorCode::kInvalidData, std::string(kHeadOwner) + ": sample at " +
                                                           std::to_string(sample.stamps.system->ns) +
                                                           " ns has a pan or tilt angle that is not finite");
}

}  // namespace

hal::Result<std::unique_ptr<HeadPoseHistory>> HeadPoseHistory::create(const HeadPoseHistoryConfig& config) {
  if (auto valid =
          TimeOrderedRing<hal::HeadJointSample>::validate(config.capacity, config.max_gap_ns, kHeadOwner);
      !valid) {
    return tl::unexpected(valid.error());
  }
  return std::unique_ptr<HeadPoseHistory>(new HeadPoseHistory(config));
}

HeadPoseHistory::HeadPoseHistory(const HeadPoseHistoryConfig& config)
    : config_(config), ring_(config.capacity, config.max_gap_ns, kHeadOwner) {}

hal::Status HeadPoseHistory::push(const hal::HeadJointSample& sample) {
  return ring_.push(sample, check_angles_finite);
}

HeadLookup HeadPoseHistory::lookup(hal::SystemTime t) const {
  const Around<hal::HeadJointSample> around = ring_.around(t);
  HeadLookup answer;
  answer.status = around.status;
  answer.newest = around.newest;
  if (around.status != LookupStatus::kPose) return answer;
  answer.sample = around.nearer;
  answer.nearest_sample_ns = around.nearest_ns;
  if (around.fraction == 0) return answer;  // a sample at t
  const double f = around.fraction;
  answer.sample.stamps.system = t;
  answer.sample.pan_rad = (1.0 - f) * around.before.pan_rad + f * around.after.pan_rad;
  answer.sample.tilt_rad = (1.0 - f) * around.before.tilt_rad + f * around.after.tilt_rad;
  return answer;
}

std::optional<hal::HeadJointSample> HeadPoseHistory::last_before(hal::SystemTime t) const {
  const Around<hal::HeadJointSample> around = ring_.around(t);
  switch (around.status) {
    case LookupStatus::kPose:
    case LookupStatus::kGap:
      return around.before;
    case LookupStatus::kNotYet:
      if (around.newest) return around.before;
      return std::nullopt;
    case LookupStatus::kTooOld:
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<Eigen::Isometry3d> vehicle_from_camera(const hal::PanTiltChain& chain,
                                                     const HeadLookup& joints) {
  if (joints.status != LookupStatus::kPose) return std::nullopt;
  return vehicle_from_camera(chain, joints.sample.pan_rad, joints.sample.tilt_rad);
}

}  // namespace ravon::timesync
