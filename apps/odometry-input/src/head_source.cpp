#include "odometry_input/head_source.hpp"

#include "mocks/can/simulated_vehicle_bus.hpp"
#include "odometry_input/clock_health.hpp"

namespace ravon::odometry_input {

hal::Result<std::unique_ptr<HeadSource>> HeadSource::create(std::unique_ptr<hal::CanBus> bus,
                                                            const timesync::ClockMapperConfig& clock,
                                                            const drivers::can::PtuDecoderConfig& decoder) {
  auto mapper = timesync::ClockMapper::create(clock);
  if (!mapper) return tl::unexpected(mapper.error());
  if (auto started = bus->start(); !started) return tl::unexpected(started.error());
  return std::unique_ptr<HeadSource>(new HeadSource(std::move(bus), decoder, std::move(*mapper)));
}

HeadSource::~HeadSource() {
  bus_->stop();
}

hal::Result<hal::HeadJointSample> HeadSource::next(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0)
      return hal::make_error(hal::ErrorCode::kTimeout, "no complete pan/tilt unit sample in time");
    auto frame = bus_->receive(left);
    if (!frame) return tl::unexpected(frame.error());
    // Refused and foreign frames are counted in the decoder's statistics.
    const drivers::can::PtuDecodeResult decoded = decoder_.push(*frame);
    if (!decoded.sample) continue;
    hal::HeadJointSample sample = *decoded.sample;
    auto mapped = mapper_.stamp(sample.stamps);
    if (!mapped) return tl::unexpected(mapped.error());
    last_mapped_ = *mapped;
    return sample;
  }
}

drivers::dds::TimeHealth HeadSource::time_health(hal::SystemTime now) const {
  return clock_health("ptu", mapper_, last_mapped_, now);
}

hal::Result<std::unique_ptr<HeadSource>> sim_ptu_source(std::span<const hal::HeadJointSample> samples,
                                                        const timesync::ClockMapperConfig& clock,
                                                        std::uint32_t bitrate) {
  return HeadSource::create(mocks::can::simulated_vehicle_bus({}, samples, bitrate), clock);
}

}  // namespace ravon::odometry_input
