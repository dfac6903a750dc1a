#pragma once
#include <array>
#include <cstdint>

#include "hal/geometry.hpp"
#include "hal/time.hpp"

namespace ravon::hal {

// One wheel-odometry pose, as the kinematics integrate it from one encoder DSP sample.
struct OdometrySample {
  Stamps stamps;               // the DSP's time of the wheel sample and its host receive stamp
  std::uint32_t sequence = 0;  // the wheel sample's sequence number
  Pose2 pose;                  // odom_from_vehicle, starting at the identity
  // Covariance of (x, y, yaw), row-major; it grows with the distance driven and the angle turned.
  std::array<double, 9> covariance{};
  double distance_m = 0;     // path length driven since the start
  std::uint16_t status = 0;  // the DSP status flags of the wheel sample
};

}  // namespace ravon::hal
