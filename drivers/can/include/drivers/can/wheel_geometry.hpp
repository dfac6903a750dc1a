#pragma once
// The vehicle's wheel geometry, as the rig configuration gives it. The vehicle frame has its origin
// midway between the axles and the wheel centres, x forward, y left; wheels are FL, FR, RL, RR.
#include "hal/result.hpp"

namespace ravon::drivers::can {

enum class SteeringMode {
  kSkidSteer,          // no steering: left and right wheel speeds, turning through an effective track
  kAckermann,          // the front wheels steer, the rear wheels roll straight
  kFourWheelSteering,  // every wheel steers (RAVON)
};

const char* to_string(SteeringMode mode);

struct WheelGeometry {
  SteeringMode mode = SteeringMode::kFourWheelSteering;
  double wheel_radius_m = 0.3;
  double ticks_per_revolution = 1024;
  double wheelbase_m = 1.2;  // front axle to rear axle
  double track_m = 0.9;      // left wheel centre to right wheel centre
  // Skid-steer only: the track that turns the left/right speed difference into yaw rate. Wheels that
  // slide sideways while turning make it wider than track_m.
  double effective_track_m = 0.9;
};

// Refuses a geometry that cannot describe a vehicle, naming the field and its value.
hal::Status validate(const WheelGeometry& geometry);

}  // namespace ravon::drivers::can
