#pragma once
#include <array>
#include <cstdint>
#include <optional>

#include "drivers/can/wheel_geometry.hpp"
#include "hal/odometry.hpp"
#include "hal/result.hpp"
#include "hal/wheels.hpp"

namespace ravon::drivers::can {

// The vehicle's motion between two wheel samples, in the vehicle frame at the first of them.
struct BodyMotion {
  double forward_m = 0;
  double left_m = 0;
  double yaw_rad = 0;
};

// Variances added per step, proportional to what the step did: the uncertainty grows with the
// distance driven and with the angle turned.
struct OdometryNoise {
  double forward_variance_per_m = 1e-4;  // m^2 per m driven
  double lateral_variance_per_m = 1e-5;  // m^2 per m driven
  double yaw_variance_per_m = 1e-5;      // rad^2 per m driven
  double yaw_variance_per_rad = 1e-3;    // rad^2 per rad turned
};

// Rigid-body motion from the rolled distance of each wheel and its steering angle. Skid-steer uses
// left/right means and the effective track; the steered modes solve the rolling and no-side-slip
// constraints of all wheels in the least-squares sense. Wheels flagged faulty in `status` are left out.
BodyMotion body_motion(const WheelGeometry& geometry, const std::array<double, 4>& rolled_m,
                       const std::array<double, 4>& steering_rad, std::uint16_t status);

// The pose after moving by `motion` along a constant-curvature arc (the SE(2) exponential).
hal::Pose2 compose(const hal::Pose2& pose, const BodyMotion& motion);

// Integrates wheel samples into planar poses with a growing covariance.
class WheelOdometry {
 public:
  static hal::Result<WheelOdometry> create(const WheelGeometry& geometry, const OdometryNoise& noise = {});

  // The first sample sets the start (the identity); each later one moves on from the one before.
  hal::OdometrySample update(const hal::WheelSample& sample);
  const WheelGeometry& geometry() const { return geometry_; }

 private:
  WheelOdometry(const WheelGeometry& geometry, const OdometryNoise& noise);
  void propagate_covariance(const hal::Pose2& before, const BodyMotion& motion, double distance_m);

  WheelGeometry geometry_;
  OdometryNoise noise_;
  std::optional<hal::WheelSample> previous_;
  hal::OdometrySample current_;
};

}  // namespace ravon::drivers::can
