#include "odometry_input/can_source.hpp"

#include "odometry_input/clock_health.hpp"

namespace ravon::odometry_input {

hal::Result<std::unique_ptr<CanSource>> CanSource::create(std::unique_ptr<hal::CanBus> bus,
                                                          const drivers::can::WheelGeometry& geometry,
                                                          const timesync::ClockMapperConfig& clock,
                                                          const drivers::can::DspDecoderConfig& decoder) {
  auto odometry = drivers::can::WheelOdometry::create(geometry);
  if (!odometry) return tl::unexpected(odometry.error());
  auto mapper = timesync::ClockMapper::create(clock);
  if (!mapper) return tl::unexpected(mapper.error());
  if (auto started = bus->start(); !started) return tl::unexpected(started.error());
  return std::unique_ptr<CanSource>(
      new CanSource(std::move(bus), decoder, std::move(*odometry), std::move(*mapper)));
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
    // Refused frames are counted in the decoder's statistics.
    const drivers::can::DspDecodeResult decoded = decoder_.push(*frame);
    if (!decoded.sample) continue;
    hal::WheelSample sample = *decoded.sample;
    auto mapped = mapper_.stamp(sample.stamps);
    if (!mapped) return tl::unexpected(mapped.error());
    last_mapped_ = *mapped;
    return odometry_.update(sample);
  }
}

drivers::dds::TimeHealth CanSource::time_health(hal::SystemTime now) const {
  return clock_health("dsp", mapper_, last_mapped_, now);
}

}  // namespace ravon::odometry_input
