#include "mocks/sim/wheels.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mocks/sim/random.hpp"

namespace ravon::mocks::sim {
namespace {

struct WheelMotion {
  std::array<double, 4> surface_speed_mps;
  std::array<double, 4> steering_rad;
};

WheelMotion wheel_motion(const VehicleState& state, const WheelConfig& config, double reference_x,
                         const std::array<std::array<double, 2>, 4>& positions) {
  WheelMotion motion{};
  // Ground distance per planar distance (slope), applied to every wheel alike.
  const double slope_factor = state.planar_speed_mps > 1e-9 ? state.speed_mps / state.planar_speed_mps : 1.0;
  const double slip_factor = 1.0 / (1.0 - state.slip);
  for (std::size_t w = 0; w < 4; ++w) {
    const double x = positions[w][0] - reference_x;
    const double y = positions[w][1];
    const double along = state.planar_speed_mps - state.yaw_rate_rps * y;
    const double across = state.yaw_rate_rps * x;
    double ground;
    if (config.steering == SteeringMode::kSkid) {
      ground = along;  // skid steering scrubs sideways; the encoders see the longitudinal part
      motion.steering_rad[w] = 0;
    } else {
      ground = std::copysign(std::hypot(along, across), along);
      motion.steering_rad[w] = std::atan2(state.curvature * x, 1.0 - state.curvature * y);
    }
    motion.surface_speed_mps[w] = ground * slope_factor * slip_factor + state.spin_mps;
  }
  return motion;
}

double quantise(double value, double quantum) {
  return quantum > 0 ? quantum * std::round(value / quantum) : value;
}

}  // namespace

std::array<std::array<double, 2>, 4> WheelSimulator::wheel_positions() const {
  const double x = config_.wheelbase_m / 2;
  const double y = config_.track_m / 2;
  return {{{x, y}, {x, -y}, {-x, y}, {-x, -y}}};
}

WheelSimulator::WheelSimulator(std::uint64_t seed, const WheelConfig& config, const Trajectory& trajectory,
                               std::int64_t host_epoch_ns)
    : config_(config), clock_{config.clock_offset_us, config.clock_skew_ppm, 1'000'000, 32} {
  const auto positions = wheel_positions();
  const auto period_us = static_cast<std::uint64_t>(std::llround(1e6 / config.rate_hz));
  Rng noise(seed, Stream::kWheelNoise);
  Rng jitter(seed, Stream::kWheelJitter);
  const double ticks_per_metre = config.ticks_per_revolution / (2 * std::numbers::pi * config.wheel_radius_m);

  std::array<double, 4> ideal{};
  std::array<double, 4> measured{};
  std::int64_t integrated_ns = 0;
  std::int64_t previous_arrival = 0;
  for (std::uint64_t j = 0;; ++j) {
    const std::uint64_t counter = config.clock_offset_us + j * period_us;
    const auto t_ns = static_cast<std::int64_t>(std::llround(clock_.true_ns_at(counter)));
    if (t_ns > trajectory.duration_ns()) break;
    // Integrate the wheels' surface speeds up to this sample on the trajectory's own step.
    std::array<double, 4> increment{};
    while (integrated_ns < t_ns) {
      const std::int64_t step = std::min(Trajectory::kStepNs, t_ns - integrated_ns);
      const VehicleState state = trajectory.at(integrated_ns + step / 2);
      const WheelMotion motion = wheel_motion(state, config, trajectory.reference_x_m(), positions);
      for (std::size_t w = 0; w < 4; ++w)
        increment[w] += motion.surface_speed_mps[w] * static_cast<double>(step) * 1e-9;
      integrated_ns += step;
    }
    const WheelMotion now = wheel_motion(trajectory.at(t_ns), config, trajectory.reference_x_m(), positions);
    hal::WheelSample sample;
    sample.sequence = static_cast<std::uint32_t>(j);
    sample.stamps.device = clock_.wrap(counter);
    const std::int64_t arrival =
        std::max(host_epoch_ns + t_ns + config.latency_ns +
                     static_cast<std::int64_t>(jitter.exponential(config.jitter_mean_ns)),
                 previous_arrival + 1);
    sample.stamps.host_arrival = hal::HostTime{arrival};
    previous_arrival = arrival;
    for (std::size_t w = 0; w < 4; ++w) {
      ideal[w] += increment[w];
      measured[w] += increment[w] * (1.0 + noise.normal(config.speed_noise));
      sample.ticks[w] = static_cast<std::int64_t>(std::floor(measured[w] * ticks_per_metre));
      const double steering_noise =
          config.steering == SteeringMode::kSkid ? 0.0 : noise.normal(config.steering_noise_rad);
      sample.steering_rad[w] = quantise(now.steering_rad[w] + steering_noise, config.steering_quantum_rad);
    }
    samples_.push_back(sample);
    true_ns_.push_back(t_ns);
    ideal_surface_m_.push_back(ideal);
  }
}

std::span<const hal::WheelSample> WheelSimulator::up_to(std::int64_t true_ns) const {
  const auto end = std::upper_bound(true_ns_.begin(), true_ns_.end(), true_ns);
  return {samples_.data(), static_cast<std::size_t>(end - true_ns_.begin())};
}

}  // namespace ravon::mocks::sim
