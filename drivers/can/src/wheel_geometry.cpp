#include "drivers/can/wheel_geometry.hpp"

#include <cmath>
#include <string>

namespace ravon::drivers::can {
namespace {

hal::Status require_positive(const char* field, double value) {
  if (std::isfinite(value) && value > 0) return {};
  return hal::make_error(
      hal::ErrorCode::kConfig,
      std::string("wheel geometry: ") + field + " must be a positive number, not " + std::to_string(value));
}

}  // namespace

const char* to_string(SteeringMode mode) {
  switch (mode) {
    case SteeringMode::kSkidSteer:
      return "skid-steer";
    case SteeringMode::kAckermann:
      return "ackermann";
    case SteeringMode::kFourWheelSteering:
      return "four-wheel-steering";
  }
  return "unknown";
}

hal::Status validate(const WheelGeometry& geometry) {
  return require_positive("wheel_radius_m", geometry.wheel_radius_m)
      .and_then([&] { return require_positive("ticks_per_revolution", geometry.ticks_per_revolution); })
      .and_then([&] { return require_positive("wheelbase_m", geometry.wheelbase_m); })
      .and_then([&] { return require_positive("track_m", geometry.track_m); })
      .and_then([&] { return require_positive("effective_track_m", geometry.effective_track_m); });
}

}  // namespace ravon::drivers::can
