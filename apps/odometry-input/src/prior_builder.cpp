#include "odometry_input/prior_builder.hpp"

#include <cmath>
#include <numbers>

namespace ravon::odometry_input {
namespace {

FramePrior none(NoPrior reason) {
  FramePrior prior;
  prior.reason = reason;
  return prior;
}

// Why `lookup` gives no pose at `t`, the frame's system time.
FramePrior refused(const timesync::Lookup& lookup, hal::SystemTime t, std::int64_t silent_after_ns) {
  switch (lookup.status) {
    case timesync::LookupStatus::kNotYet: {
      if (!lookup.newest) return none(NoPrior::kNotYet);
      FramePrior prior = none(NoPrior::kNotYet);
      prior.behind_ns = t.ns - lookup.newest->ns;
      if (prior.behind_ns > silent_after_ns) prior.reason = NoPrior::kSilent;
      return prior;
    }
    case timesync::LookupStatus::kTooOld:
      return none(NoPrior::kTooOld);
    case timesync::LookupStatus::kGap: {
      FramePrior prior = none(NoPrior::kGap);
      prior.gap_cause = "samples too far apart";
      return prior;
    }
    case timesync::LookupStatus::kPose:
      break;
  }
  return none(NoPrior::kNone);
}

}  // namespace

const char* to_string(NoPrior reason) {
  switch (reason) {
    case NoPrior::kNone:
      return "prior";
    case NoPrior::kNoOdometry:
      return "no odometry configured";
    case NoPrior::kFirstFrame:
      return "first frame";
    case NoPrior::kNotYet:
      return "odometry not yet there";
    case NoPrior::kSilent:
      return "odometry silent";
    case NoPrior::kGap:
      return "odometry gap";
    case NoPrior::kTooOld:
      return "odometry too old";
    case NoPrior::kNoHeadPose:
      return "head pose unknown";
  }
  return "?";
}

vo::OdometryDelta odometry_delta(const timesync::Lookup& from, const timesync::Lookup& to,
                                 std::int64_t interval_ns, const drivers::can::OdometryNoise& noise) {
  const hal::Pose2& p = from.sample.pose;
  const hal::Pose2& q = to.sample.pose;
  const double c = std::cos(p.yaw);
  const double s = std::sin(p.yaw);
  vo::OdometryDelta d;
  d.forward_m = c * (q.x - p.x) + s * (q.y - p.y);
  d.left_m = -s * (q.x - p.x) + c * (q.y - p.y);
  d.yaw_rad = std::remainder(q.yaw - p.yaw, 2 * std::numbers::pi);
  const double distance = std::abs(to.sample.distance_m - from.sample.distance_m);
  d.covariance =
      Eigen::Vector3d(noise.forward_variance_per_m * distance, noise.lateral_variance_per_m * distance,
                      noise.yaw_variance_per_m * distance + noise.yaw_variance_per_rad * std::abs(d.yaw_rad))
          .asDiagonal();
  d.interval_s = static_cast<double>(interval_ns) * 1e-9;
  d.age_s = static_cast<double>(to.nearest_sample_ns) * 1e-9;
  return d;
}

PriorBuilder::PriorBuilder(const OdometryFeed* feed, const Eigen::Isometry3d& vehicle_from_camera,
                           const PriorConfig& config)
    : feed_(feed),
      history_(feed != nullptr ? &feed->history() : nullptr),
      vehicle_from_camera_(vehicle_from_camera),
      config_(config) {}

PriorBuilder::PriorBuilder(const timesync::OdometryHistory* history,
                           const Eigen::Isometry3d& vehicle_from_camera, const PriorConfig& config)
    : history_(history), vehicle_from_camera_(vehicle_from_camera), config_(config) {}

FramePrior PriorBuilder::delta(std::optional<hal::SystemTime> previous, hal::SystemTime current) const {
  if (history_ == nullptr) return none(NoPrior::kNoOdometry);
  if (!previous) return none(NoPrior::kFirstFrame);
  const timesync::Lookup to = history_->lookup(current);
  if (to.status != timesync::LookupStatus::kPose) return refused(to, current, config_.silent_after_ns);
  const timesync::Lookup from = history_->lookup(*previous);
  if (from.status != timesync::LookupStatus::kPose) return refused(from, *previous, config_.silent_after_ns);
  if (feed_ != nullptr) {
    if (const auto gap = feed_->gap_between(*previous, current)) {
      FramePrior prior = none(NoPrior::kGap);
      prior.gap_cause = gap->cause;
      return prior;
    }
  }
  if (from.nearest_sample_ns > config_.max_sample_age_ns || to.nearest_sample_ns > config_.max_sample_age_ns)
    return none(NoPrior::kTooOld);
  FramePrior prior = none(NoPrior::kNone);
  prior.delta = odometry_delta(from, to, current.ns - previous->ns, config_.noise);
  return prior;
}

FramePrior PriorBuilder::build(std::optional<hal::SystemTime> previous, hal::SystemTime current) const {
  FramePrior prior = delta(previous, current);
  if (prior.delta) prior.prior = vo::camera_prior(*prior.delta, vehicle_from_camera_, config_.uncertainty);
  return prior;
}

FramePrior PriorBuilder::build(std::optional<hal::SystemTime> previous, hal::SystemTime current,
                               const Eigen::Isometry3d& vehicle_from_camera_before,
                               const Eigen::Isometry3d& vehicle_from_camera_now) const {
  FramePrior prior = delta(previous, current);
  if (prior.delta) {
    prior.prior = vo::camera_prior(*prior.delta, vehicle_from_camera_before, vehicle_from_camera_now,
                                   config_.uncertainty);
  }
  return prior;
}

}  // namespace ravon::odometry_input
