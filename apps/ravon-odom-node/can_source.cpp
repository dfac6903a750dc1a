#include "can_source.hpp"

namespace ravon::odom_node {

hal::Result<std::unique_ptr<CanSource>> CanSource::create(std::unique_ptr<hal::CanBus> bus,
                                                          const drivers::can::WheelGeometry& geometry) {
  auto odometry = drivers::can::WheelOdometry::create(geometry);
  if (!odometry) return tl::unexpected(odometry.error());
  if (auto started = bus->start(); !started) return tl::unexpected(started.error());
  return std::unique_ptr<CanSource>(new CanSource(std::move(bus), std::move(*odometry)));
}

CanSource::~CanSource() {
  bus_->stop();
}

hal::Result<hal::OdometrySample> CanSource::next(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return hal::make_error(hal::ErrorCode::kTimeout, "no complete DSP sample in time");
    auto frame = bus_->receive(left);
    if (!frame) return tl::unexpected(frame.error());
    // Refused frames are counted in the decoder's statistics, which the node reports at exit.
    const drivers::can::DspDecodeResult decoded = decoder_.push(*frame);
    if (decoded.sample) return odometry_.update(*decoded.sample);
  }
}

drivers::dds::TimeHealth CanSource::time_health(hal::SystemTime now) const {
  const auto& s = decoder_.statistics();
  return {now, "dsp", false, 0, 0, s.samples, s.rejected_total(), s.restarts, 0};
}

}  // namespace ravon::odom_node
