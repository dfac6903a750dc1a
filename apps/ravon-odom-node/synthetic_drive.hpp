#pragma once
// A scripted drive for ravon-odom-node when no CAN bus is attached: a straight line or a circle at a
// constant speed, with a covariance that grows with the distance driven, as wheel odometry's does.
#include <cstdint>

#include "hal/odometry.hpp"
#include "hal/result.hpp"

namespace ravon::odom_node {

enum class DriveShape { kLine, kCircle };

struct SyntheticDriveConfig {
  DriveShape shape = DriveShape::kCircle;
  double speed_mps = 1.0;
  double yaw_rate_rps = 0.2;             // circles only
  double forward_variance_per_m = 1e-4;  // m^2 per m driven
  double lateral_variance_per_m = 1e-5;  // m^2 per m driven
  double yaw_variance_per_m = 1e-5;      // rad^2 per m driven
};

hal::Status validate(const SyntheticDriveConfig& config);

class SyntheticDrive {
 public:
  explicit SyntheticDrive(const SyntheticDriveConfig& config) : config_(config) {}

  // The sample `elapsed_ns` after the start, stamped `now`: the synthetic source samples on the host
  // clock, so its device time is the elapsed time and its mapped system time is `now` exactly.
  hal::OdometrySample sample(std::int64_t elapsed_ns, hal::HostTime now);

 private:
  SyntheticDriveConfig config_;
  std::uint32_t sequence_ = 0;
};

}  // namespace ravon::odom_node
