#include "mock_dsp.hpp"

#include <array>
#include <cmath>

#include "drivers/dds/host_clock.hpp"
#include "mocks/can/dsp_emitter.hpp"

namespace ravon::odom_node {

MockDsp::MockDsp(mocks::can::ScriptedCanBus& bus, const drivers::can::WheelGeometry& geometry,
                 const SyntheticDriveConfig& drive, double rate_hz)
    : bus_(bus), geometry_(geometry), drive_(drive), rate_hz_(rate_hz), thread_([this] { run(); }) {}

MockDsp::~MockDsp() {
  stop_.store(true);
  thread_.join();
}

void MockDsp::run() {
  mocks::can::DspEmitter emitter(bus_);
  const double half_base = geometry_.wheelbase_m / 2;
  const double half_track = geometry_.track_m / 2;
  // Wheel centres in the vehicle frame: FL, FR, RL, RR.
  const std::array<std::array<double, 2>, 4> wheels{{{half_base, half_track},
                                                     {half_base, -half_track},
                                                     {-half_base, half_track},
                                                     {-half_base, -half_track}}};
  const double metres_per_tick = 2 * M_PI * geometry_.wheel_radius_m / geometry_.ticks_per_revolution;
  const double yaw_rate = drive_.shape == DriveShape::kCircle ? drive_.yaw_rate_rps : 0.0;
  const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / rate_hz_));
  // The DSP's microsecond counter has its own origin, far from the host's.
  constexpr std::uint64_t kDspStartUs = 123'456'789;

  std::array<double, 4> rolled_m{};
  auto due = std::chrono::steady_clock::now();
  for (std::uint32_t k = 0; !stop_.load(); ++k) {
    std::this_thread::sleep_until(due);
    due += period;
    const double dt = 1 / rate_hz_;
    hal::WheelSample sample;
    sample.sequence = k;
    sample.stamps.device = {
        (kDspStartUs + static_cast<std::uint64_t>(k) * static_cast<std::uint64_t>(1e6 / rate_hz_)) &
            0xFFFF'FFFFULL,
        1'000'000, 32};
    sample.stamps.host_arrival = drivers::dds::host_now();
    for (std::size_t w = 0; w < wheels.size(); ++w) {
      // A rigid body moving at (speed, 0) and turning at yaw_rate: each wheel rolls along its own velocity.
      const double along = drive_.speed_mps - yaw_rate * wheels[w][1];
      const double across = yaw_rate * wheels[w][0];
      if (k > 0) rolled_m[w] += std::hypot(along, across) * dt;
      sample.ticks[w] = static_cast<std::int64_t>(std::floor(rolled_m[w] / metres_per_tick));
      sample.steering_rad[w] = std::atan2(across, along);
    }
    emitter.emit(sample);
  }
}

}  // namespace ravon::odom_node
