#include "synthetic_drive.hpp"

#include <cmath>
#include <string>

namespace ravon::odom_node {

hal::Status validate(const SyntheticDriveConfig& config) {
  const auto refuse = [](const std::string& why) { return hal::make_error(hal::ErrorCode::kConfig, why); };
  if (!std::isfinite(config.speed_mps)) return refuse("--speed must be finite");
  if (config.shape == DriveShape::kCircle &&
      !(std::isfinite(config.yaw_rate_rps) && config.yaw_rate_rps != 0))
    return refuse("--yaw-rate must be finite and non-zero for a circle");
  if (!(config.forward_variance_per_m >= 0 && config.lateral_variance_per_m >= 0 &&
        config.yaw_variance_per_m >= 0))
    return refuse("the variances per metre must not be negative");
  return {};
}

hal::OdometrySample SyntheticDrive::sample(std::int64_t elapsed_ns, hal::HostTime now) {
  const double t = static_cast<double>(elapsed_ns) * 1e-9;
  const double v = config_.speed_mps;
  hal::OdometrySample s;
  s.stamps.device = hal::DeviceTime{static_cast<std::uint64_t>(elapsed_ns), 1'000'000'000, 64};
  s.stamps.host_arrival = now;
  s.stamps.system = hal::SystemTime{now.ns};
  s.sequence = sequence_++;
  if (config_.shape == DriveShape::kLine) {
    s.pose = {v * t, 0, 0};
  } else {
    const double w = config_.yaw_rate_rps;
    const double yaw = w * t;
    s.pose = {v / w * std::sin(yaw), v / w * (1 - std::cos(yaw)), std::remainder(yaw, 2 * M_PI)};
  }
  s.distance_m = std::abs(v) * t;
  // Forward and lateral variance in the vehicle frame, turned into the odometry frame: R diag(f, l) R^T.
  const double f = config_.forward_variance_per_m * s.distance_m;
  const double l = config_.lateral_variance_per_m * s.distance_m;
  const double c = std::cos(s.pose.yaw);
  const double n = std::sin(s.pose.yaw);
  const double xy = (f - l) * c * n;
  s.covariance = {f * c * c + l * n * n,
                  xy,
                  0,
                  xy,
                  f * n * n + l * c * c,
                  0,
                  0,
                  0,
                  config_.yaw_variance_per_m * s.distance_m};
  return s;
}

}  // namespace ravon::odom_node
