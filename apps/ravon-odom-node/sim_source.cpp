#include "sim_source.hpp"

#include <algorithm>
#include <thread>
#include <vector>

#include "mocks/can/sim_wheel_geometry.hpp"
#include "odometry_input/rig_source.hpp"

namespace ravon::odom_node {

hal::Result<std::unique_ptr<SimSource>> SimSource::create(const SimSourceConfig& config) {
  if (auto valid = mocks::sim::validate(config.world); !valid) return tl::unexpected(valid.error());
  if (!(config.speed > 0) || !(config.start_s >= 0))
    return hal::make_error(hal::ErrorCode::kConfig,
                           "--sim-speed must be positive and --sim-start not negative");
  const mocks::sim::Terrain terrain(config.world.seed);
  const mocks::sim::Trajectory trajectory(config.world.scenario, config.world.wheels, terrain);
  const mocks::sim::WheelSimulator wheels(config.world.seed, config.world.wheels, trajectory,
                                          config.world.camera_clock.host_epoch_ns);
  const auto start_ns = static_cast<std::int64_t>(config.start_s * 1e9);
  const auto& true_ns = wheels.true_ns();
  const auto first = std::lower_bound(true_ns.begin(), true_ns.end(), start_ns) - true_ns.begin();
  if (static_cast<std::size_t>(first) >= true_ns.size())
    return hal::make_error(hal::ErrorCode::kConfig, "--sim-start is after the end of the drive");
  const std::vector<hal::WheelSample> played(wheels.samples().begin() + first, wheels.samples().end());
  auto dsp = odometry_input::sim_dsp_source(played, mocks::can::wheel_geometry_of(config.world.wheels),
                                            config.clock);
  if (!dsp) return tl::unexpected(dsp.error());
  return std::unique_ptr<SimSource>(new SimSource(config, std::move(*dsp)));
}

hal::Result<hal::OdometrySample> SimSource::next(std::chrono::milliseconds timeout) {
  if (!pending_) {
    auto sample = dsp_->next(timeout);
    if (!sample) return sample;
    pending_ = *sample;
  }
  const std::int64_t stamp = pending_->stamps.system.value_or(hal::SystemTime{}).ns;
  if (!first_stamp_ns_) {
    first_stamp_ns_ = stamp;
    started_ = std::chrono::steady_clock::now();
  }
  const auto due = started_ + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                  static_cast<double>(stamp - *first_stamp_ns_) / config_.speed));
  if (due > std::chrono::steady_clock::now() + timeout) {
    std::this_thread::sleep_for(timeout);
    return hal::make_error(hal::ErrorCode::kTimeout, "the next simulated sample is not due yet");
  }
  std::this_thread::sleep_until(due);
  hal::OdometrySample sample = *pending_;
  pending_.reset();
  return sample;
}

}  // namespace ravon::odom_node
