#include "sim_odometry.hpp"

#include <cmath>

#include "drivers/can/wheel_odometry.hpp"
#include "mocks/can/sim_wheel_geometry.hpp"

namespace ravon::sweep {
namespace {

hal::SystemTime at(std::int64_t true_ns) {
  return hal::SystemTime{true_ns};
}

}  // namespace

hal::Result<SimOdometry> SimOdometry::create(const mocks::sim::SimWorld& world) {
  const auto& samples = world.wheels().samples();
  const auto& true_ns = world.wheels().true_ns();
  auto history =
      timesync::OdometryHistory::create({.capacity = samples.size() + 1, .max_gap_ns = 100'000'000});
  if (!history) return tl::unexpected(history.error());
  auto odometry = drivers::can::WheelOdometry::create(mocks::can::wheel_geometry_of(world.config().wheels));
  if (!odometry) return tl::unexpected(odometry.error());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    hal::OdometrySample pose = odometry->update(samples[i]);
    pose.stamps.system = at(true_ns[i]);
    if (auto pushed = (*history)->push(pose); !pushed) return tl::unexpected(pushed.error());
  }
  return SimOdometry(std::move(*history));
}

hal::Result<vo::OdometryDelta> SimOdometry::delta(std::int64_t from_ns, std::int64_t to_ns) const {
  const timesync::Lookup a = history_->lookup(at(from_ns));
  const timesync::Lookup b = history_->lookup(at(to_ns));
  for (const auto* l : {&a, &b}) {
    if (l->status != timesync::LookupStatus::kPose) {
      return tl::unexpected(hal::Error{hal::ErrorCode::kInvalidData,
                                       std::string("odometry lookup: ") + timesync::to_string(l->status)});
    }
  }
  const hal::Pose2& p = a.sample.pose;
  const hal::Pose2& q = b.sample.pose;
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  vo::OdometryDelta d;
  d.forward_m = c * (q.x - p.x) + s * (q.y - p.y);
  d.left_m = -s * (q.x - p.x) + c * (q.y - p.y);
  d.yaw_rad = std::remainder(q.yaw - p.yaw, 2 * 3.14159265358979323846);
  // The kinematics' own noise model for this step (drivers/can OdometryNoise): the difference of the
  // accumulated covariances would also carry the growth of the absolute position's uncertainty.
  const drivers::can::OdometryNoise noise;
  const double distance = std::abs(b.sample.distance_m - a.sample.distance_m);
  d.covariance =
      Eigen::Vector3d(noise.forward_variance_per_m * distance, noise.lateral_variance_per_m * distance,
                      noise.yaw_variance_per_m * distance + noise.yaw_variance_per_rad * std::abs(d.yaw_rad))
          .asDiagonal();
  d.interval_s = static_cast<double>(to_ns - from_ns) * 1e-9;
  d.age_s = static_cast<double>(b.nearest_sample_ns) * 1e-9;
  return d;
}

}  // namespace ravon::sweep
