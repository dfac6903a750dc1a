#include "derived_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "vo/hal_transform.hpp"

namespace ravon::kitti_filter {
namespace {

tl::unexpected<hal::Error> invalid(const std::string& message) {
  return hal::make_error(hal::ErrorCode::kConfig, "derived odometry: " + message);
}

// The pose at time t between the two truth poses around it (linear translation, geodesic rotation);
// before the first or after the last it extrapolates the nearest interval's motion.
Eigen::Isometry3d interpolate(const std::vector<hal::StampedPose>& truth,
                              const std::vector<Eigen::Isometry3d>& poses, double t_ns) {
  std::size_t j = 0;
  while (j + 2 < truth.size() && static_cast<double>(truth[j + 1].t_ns) <= t_ns) ++j;
  const double t0 = static_cast<double>(truth[j].t_ns);
  const double f = (t_ns - t0) / (static_cast<double>(truth[j + 1].t_ns) - t0);
  const Eigen::Isometry3d& a = poses[j];
  const Eigen::Isometry3d& b = poses[j + 1];
  const Eigen::AngleAxisd step(a.linear().transpose() * b.linear());
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = a.linear() * Eigen::AngleAxisd(f * step.angle(), step.axis()).toRotationMatrix();
  m.translation() = (1 - f) * a.translation() + f * b.translation();
  return m;
}

hal::Pose2 planar(const Eigen::Isometry3d& m) {
  return {m.translation().x(), m.translation().y(), std::atan2(m(1, 0), m(0, 0))};
}

// q seen from p.
hal::Pose2 relative(const hal::Pose2& p, const hal::Pose2& q) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return {c * (q.x - p.x) + s * (q.y - p.y), -s * (q.x - p.x) + c * (q.y - p.y),
          std::remainder(q.yaw - p.yaw, 2 * std::numbers::pi)};
}

double quantise(double distance_m, double tick_m) {
  return tick_m > 0 ? tick_m * std::trunc(distance_m / tick_m) : distance_m;
}

}  // namespace

hal::RigidTransform kitti_body_from_left() {
  return hal::RigidTransform{.rotation = {0, 0, 1, -1, 0, 0, 0, -1, 0}, .translation = {0, 0, 0}};
}

hal::Result<DerivedOdometry> DerivedOdometry::create(const std::vector<hal::StampedPose>& truth,
                                                     const DerivedOdometryOptions& options) {
  if (truth.size() < 2) return invalid("needs at least 2 ground-truth poses");
  for (std::size_t i = 1; i < truth.size(); ++i) {
    if (truth[i].t_ns <= truth[i - 1].t_ns) {
      return invalid("ground-truth time " + std::to_string(truth[i].t_ns) + " ns of pose " +
                     std::to_string(i) + " does not increase");
    }
  }
  if (!(options.rate_hz > 0 && options.rate_hz <= 1e6)) {
    return invalid("rate " + std::to_string(options.rate_hz) + " Hz outside (0, 1e6]");
  }
  if (!(options.tick_m >= 0) || !(options.yaw_rate_sigma_rad_s >= 0) ||
      !(std::abs(options.scale_error) < 0.5)) {
    return invalid("tick and yaw-rate noise must be >= 0 and the scale error within +-0.5");
  }
  if (!(options.min_time_offset_s <= options.max_time_offset_s)) {
    return invalid("min time offset exceeds max time offset");
  }
  std::mt19937_64 rng(options.seed);
  const double offset_s =
      options.time_offset_s
          ? *options.time_offset_s
          : std::uniform_real_distribution<double>(options.min_time_offset_s, options.max_time_offset_s)(rng);
  DerivedOdometry odometry(options, offset_s);
  odometry.first_ns_ = truth.front().t_ns;
  odometry.dt_ns_ = std::max<std::int64_t>(1, std::llround(1e9 / options.rate_hz));

  const Eigen::Isometry3d camera_from_vehicle = vo::to_isometry(kitti_body_from_left()).inverse();
  std::vector<Eigen::Isometry3d> vehicle;
  vehicle.reserve(truth.size());
  for (const auto& p : truth) vehicle.push_back(vo::to_isometry(p.pose) * camera_from_vehicle);
  const Eigen::Isometry3d plane_from_world = vehicle.front().inverse();
  for (auto& v : vehicle) v = plane_from_world * v;

  const double dt_s = static_cast<double>(odometry.dt_ns_) * 1e-9;
  std::normal_distribution<double> yaw_noise(0.0, options.yaw_rate_sigma_rad_s * dt_s);
  const std::int64_t span_ns = truth.back().t_ns - truth.front().t_ns;
  const std::size_t samples = static_cast<std::size_t>(span_ns / odometry.dt_ns_) + 2;
  odometry.poses_.reserve(samples);
  odometry.distance_m_.reserve(samples);
  hal::Pose2 previous_true;
  double true_path_m = 0;
  for (std::size_t k = 0; k < samples; ++k) {
    const double stamp_ns =
        static_cast<double>(odometry.first_ns_ + static_cast<std::int64_t>(k) * odometry.dt_ns_);
    const hal::Pose2 now_true = planar(interpolate(truth, vehicle, stamp_ns - offset_s * 1e9));
    if (k == 0) {
      odometry.poses_.push_back(now_true);
      odometry.distance_m_.push_back(0);
      previous_true = now_true;
      continue;
    }
    const hal::Pose2 step = relative(previous_true, now_true);
    previous_true = now_true;
    const double true_step_m = std::copysign(std::hypot(step.x, step.y), step.x);
    true_path_m += true_step_m;
    const double measured_path_m = quantise((1 + options.scale_error) * true_path_m, options.tick_m);
    const double measured_step_m = measured_path_m - odometry.distance_m_.back();
    // The encoders measure how far, the true increment says in which direction.
    const double along = true_step_m != 0 ? measured_step_m / true_step_m : 0;
    const double mx = true_step_m != 0 ? step.x * along : measured_step_m;
    const double my = step.y * along;
    const double yaw = step.yaw + yaw_noise(rng);
    const hal::Pose2& last = odometry.poses_.back();
    const double c = std::cos(last.yaw), s = std::sin(last.yaw);
    odometry.poses_.push_back({last.x + c * mx - s * my, last.y + s * mx + c * my, last.yaw + yaw});
    odometry.distance_m_.push_back(measured_path_m);
  }
  return odometry;
}

std::pair<std::size_t, double> DerivedOdometry::locate(std::int64_t stamp_ns) const {
  const double index = static_cast<double>(stamp_ns - first_ns_) / static_cast<double>(dt_ns_);
  const double last = static_cast<double>(poses_.size() - 1);
  const double clamped = std::clamp(index, 0.0, last);
  const std::size_t k = std::min(static_cast<std::size_t>(clamped), poses_.size() - 2);
  return {k, clamped - static_cast<double>(k)};
}

hal::Pose2 DerivedOdometry::pose_at(std::int64_t stamp_ns) const {
  const auto [k, f] = locate(stamp_ns);
  const hal::Pose2& a = poses_[k];
  const hal::Pose2& b = poses_[k + 1];
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.yaw + f * (b.yaw - a.yaw)};
}

double DerivedOdometry::distance_at(std::int64_t stamp_ns) const {
  const auto [k, f] = locate(stamp_ns);
  return distance_m_[k] + f * (distance_m_[k + 1] - distance_m_[k]);
}

std::pair<std::size_t, std::size_t> DerivedOdometry::rate_window(std::int64_t stamp_ns) const {
  // 50 ms up to the stamp, so one sample's noise does not pose as a change of speed.
  const auto span = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(0.05 * options_.rate_hz)));
  const std::size_t end = std::min(std::max(locate(stamp_ns).first + 1, span), poses_.size() - 1);
  return {end >= span ? end - span : 0, end};
}

double DerivedOdometry::speed_at(std::int64_t stamp_ns) const {
  const auto [start, end] = rate_window(stamp_ns);
  return (distance_m_[end] - distance_m_[start]) /
         (static_cast<double>(end - start) * static_cast<double>(dt_ns_) * 1e-9);
}

double DerivedOdometry::yaw_rate_at(std::int64_t stamp_ns) const {
  const auto [start, end] = rate_window(stamp_ns);
  return (poses_[end].yaw - poses_[start].yaw) /
         (static_cast<double>(end - start) * static_cast<double>(dt_ns_) * 1e-9);
}

hal::Result<vo::OdometryDelta> DerivedOdometry::delta(std::int64_t from_ns, std::int64_t to_ns) const {
  const std::int64_t last_ns = first_ns_ + static_cast<std::int64_t>(poses_.size() - 1) * dt_ns_;
  if (from_ns > to_ns || from_ns < first_ns_ || to_ns > last_ns) {
    return invalid("delta " + std::to_string(from_ns) + " -> " + std::to_string(to_ns) +
                   " ns outside the samples " + std::to_string(first_ns_) + " .. " + std::to_string(last_ns) +
                   " ns");
  }
  const hal::Pose2 motion = relative(pose_at(from_ns), pose_at(to_ns));
  vo::OdometryDelta d;
  d.forward_m = motion.x;
  d.left_m = motion.y;
  d.yaw_rad = motion.yaw;
  d.interval_s = static_cast<double>(to_ns - from_ns) * 1e-9;
  const std::int64_t into_sample = (to_ns - first_ns_) % dt_ns_;
  d.age_s = static_cast<double>(std::min(into_sample, dt_ns_ - into_sample)) * 1e-9;

  // The error model's own variances: the scale error as one sigma, the two encoder readings' uniform
  // truncation, the yaw-rate noise summed over the samples, and the unknown clock offset (bounded by the
  // configured maximum) acting through the change of speed between the two ends.
  const double dt_s = static_cast<double>(dt_ns_) * 1e-9;
  const double distance = std::abs(distance_at(to_ns) - distance_at(from_ns));
  const double sigma_t =
      options_.time_offset_s ? std::abs(*options_.time_offset_s) : options_.max_time_offset_s;
  const double speed_change = speed_at(to_ns) - speed_at(from_ns);
  const double turn_change = yaw_rate_at(to_ns) - yaw_rate_at(from_ns);
  const double samples = d.interval_s / dt_s;
  const double yaw_var =
      samples * std::pow(options_.yaw_rate_sigma_rad_s * dt_s, 2) + std::pow(turn_change * sigma_t, 2);
  const double forward_var = std::pow(options_.scale_error * distance, 2) +
                             options_.tick_m * options_.tick_m / 6 + std::pow(speed_change * sigma_t, 2);
  const double left_var = distance * distance / 4 * yaw_var + std::pow(options_.scale_error * d.left_m, 2);
  d.covariance = Eigen::Vector3d(forward_var, left_var, yaw_var).asDiagonal();
  return d;
}

}  // namespace ravon::kitti_filter
