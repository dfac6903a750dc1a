#include "mocks/can/sim_wheel_geometry.hpp"

namespace ravon::mocks::can {

drivers::can::WheelGeometry wheel_geometry_of(const sim::WheelConfig& wheels) {
  using drivers::can::SteeringMode;
  const auto mode = wheels.steering == sim::SteeringMode::kSkid ? SteeringMode::kSkidSteer
                    : wheels.steering == sim::SteeringMode::kAckermannFront
                        ? SteeringMode::kAckermann
                        : SteeringMode::kFourWheelSteering;
  return {.mode = mode,
          .wheel_radius_m = wheels.wheel_radius_m,
          .ticks_per_revolution = static_cast<double>(wheels.ticks_per_revolution),
          .wheelbase_m = wheels.wheelbase_m,
          .track_m = wheels.track_m,
          .effective_track_m = wheels.track_m};
}

}  // namespace ravon::mocks::can
