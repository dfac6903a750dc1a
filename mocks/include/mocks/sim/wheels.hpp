#pragma once
// Simulated encoder DSP: per-wheel cumulative encoder ticks and steering angles, sampled at the DSP's rate on
// its own clock (a 32-bit wrapping microsecond counter, hal::DeviceTime{ticks_per_second = 1e6,
// counter_bits = 32}), with host arrival stamps (constant latency + exponential jitter). Wheel order:
// front-left, front-right, rear-left, rear-right; wheel positions in the vehicle frame are (+-wheelbase/2,
// +-track/2). Kinematics: each wheel's ground velocity is the rigid-body velocity of the vehicle at its
// contact point (the path's reference point has no lateral velocity); steering angles point each wheel along
// it (zero for skid steering, and for the rear wheels with Ackermann). The surface speed of a wheel is its
// ground speed / (1 - slip) + spin (Trajectory's slip profile) times (1 + noise); ticks are floor(distance /
// (2 pi r) * ticks_per_revolution). Slopes are included: wheels roll the ground distance, not its planar
// projection.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "hal/wheels.hpp"
#include "mocks/sim/clocks.hpp"
#include "mocks/sim/config.hpp"
#include "mocks/sim/trajectory.hpp"

namespace ravon::mocks::sim {

class WheelSimulator {
 public:
  WheelSimulator(std::uint64_t seed, const WheelConfig& config, const Trajectory& trajectory,
                 std::int64_t host_epoch_ns);

  // All samples of the drive, in time order.
  const std::vector<hal::WheelSample>& samples() const { return samples_; }
  // True time (ns since the scenario start) of each sample.
  const std::vector<std::int64_t>& true_ns() const { return true_ns_; }
  // Noise-free rolling distance of each wheel's surface at each sample (slip included, noise and
  // quantisation not): the reference for wheel-odometry tests.
  const std::vector<std::array<double, 4>>& ideal_surface_m() const { return ideal_surface_m_; }
  // The samples taken at or before true time t.
  std::span<const hal::WheelSample> up_to(std::int64_t true_ns) const;
  const DeviceClock& clock() const { return clock_; }
  // Wheel contact positions (x, y) in the vehicle frame, in sample order.
  std::array<std::array<double, 2>, 4> wheel_positions() const;

 private:
  WheelConfig config_;
  DeviceClock clock_;
  std::vector<hal::WheelSample> samples_;
  std::vector<std::int64_t> true_ns_;
  std::vector<std::array<double, 4>> ideal_surface_m_;
};

}  // namespace ravon::mocks::sim
