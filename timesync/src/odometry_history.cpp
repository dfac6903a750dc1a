#include "timesync/odometry_history.hpp"

#include <cmath>
#include <string>

#include "timesync/se2.hpp"

namespace ravon::timesync {
namespace {

constexpr const char* kOdometryOwner = "odometry history";

hal::Status check_odometry_finite(const hal::OdometrySample& sample) {
  bool finite =
      std::isfinite(sample.pose.x) && std::isfinite(sample.pose.y) && std::isfinite(sample.pose.yaw);
  for (double c : sample.covariance) finite = finite && std::isfinite(c);
  if (finite) return {};
  return hal::make_error(hal::ErrorCode::kInvalidData, std::string(kOdometryOwner) + ": sample at " +
                                                           std::to_string(sample.stamps.system->ns) +
                                                           " ns has a pose or covariance that is not finite");
}

}  // namespace

hal::Result<std::unique_ptr<OdometryHistory>> OdometryHistory::create(const OdometryHistoryConfig& config) {
  if (auto valid =
          TimeOrderedRing<hal::OdometrySample>::validate(config.capacity, config.max_gap_ns, kOdometryOwner);
      !valid) {
    return tl::unexpected(valid.error());
  }
  return std::unique_ptr<OdometryHistory>(new OdometryHistory(config));
}

OdometryHistory::OdometryHistory(const OdometryHistoryConfig& config)
    : config_(config), ring_(config.capacity, config.max_gap_ns, kOdometryOwner) {}

hal::Status OdometryHistory::push(const hal::OdometrySample& sample) {
  return ring_.push(sample, check_odometry_finite);
}

Lookup OdometryHistory::lookup(hal::SystemTime t) const {
  const Around<hal::OdometrySample> around = ring_.around(t);
  Lookup answer;
  answer.status = around.status;
  answer.newest = around.newest;
  if (around.status != LookupStatus::kPose) return answer;
  answer.sample = around.nearer;
  answer.nearest_sample_ns = around.nearest_ns;
  if (around.fraction == 0) return answer;  // a sample at t
  const double f = around.fraction;
  const hal::OdometrySample& before = around.before;
  const hal::OdometrySample& after = around.after;
  answer.sample.stamps.system = t;
  answer.sample.pose = interpolate(before.pose, after.pose, f);
  answer.sample.distance_m = (1.0 - f) * before.distance_m + f * after.distance_m;
  for (std::size_t i = 0; i < answer.sample.covariance.size(); ++i) {
    answer.sample.covariance[i] = (1.0 - f) * before.covariance[i] + f * after.covariance[i];
  }
  return answer;
}

}  // namespace ravon::timesync
