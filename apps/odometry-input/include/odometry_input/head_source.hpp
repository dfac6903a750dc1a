#pragma once
// The camera head's joint angles from the pan/tilt unit on a CAN bus: frames -> drivers::can::PtuDecoder ->
// timesync::ClockMapper (the unit's clock onto system time, as the DSP's) -> samples with stamps.system
// set. /time_health reports the mapping as clock "ptu". Frames of other identifiers (the DSP's on a shared
// bus) are left alone and counted by the decoder.
#include <chrono>
#include <memory>
#include <span>

#include "drivers/can/ptu_decoder.hpp"
#include "drivers/dds/status_conversion.hpp"
#include "hal/can_bus.hpp"
#include "hal/head.hpp"
#include "hal/result.hpp"
#include "timesync/clock_mapper.hpp"

namespace ravon::odometry_input {

class HeadSource {
 public:
  // Starts `bus`; kConfig for a clock configuration the mapper refuses.
  static hal::Result<std::unique_ptr<HeadSource>> create(std::unique_ptr<hal::CanBus> bus,
                                                         const timesync::ClockMapperConfig& clock,
                                                         const drivers::can::PtuDecoderConfig& decoder = {});
  ~HeadSource();
  HeadSource(const HeadSource&) = delete;
  HeadSource& operator=(const HeadSource&) = delete;

  // The next complete sample with stamps.system mapped; kTimeout, kEndOfStream and the bus's errors as they
  // come; kInvalidData for a sample whose unit time the mapper refused (the next one may do).
  hal::Result<hal::HeadJointSample> next(std::chrono::milliseconds timeout);
  drivers::dds::TimeHealth time_health(hal::SystemTime now) const;
  const drivers::can::PtuDecoderStatistics& decoder_statistics() const { return decoder_.statistics(); }
  const timesync::ClockMapperStatistics& clock_statistics() const { return mapper_.statistics(); }

 private:
  HeadSource(std::unique_ptr<hal::CanBus> bus, const drivers::can::PtuDecoderConfig& decoder,
             timesync::ClockMapper mapper)
      : bus_(std::move(bus)), decoder_(decoder), mapper_(std::move(mapper)) {}

  std::unique_ptr<hal::CanBus> bus_;
  drivers::can::PtuDecoder decoder_;
  timesync::ClockMapper mapper_;
  timesync::MappedTime last_mapped_;
};

// The simulated unit's samples put on a mock bus as its frames (mocks::can::simulated_vehicle_bus at
// `bitrate`), then played as fast as they are received, then kEndOfStream.
hal::Result<std::unique_ptr<HeadSource>> sim_ptu_source(std::span<const hal::HeadJointSample> samples,
                                                        const timesync::ClockMapperConfig& clock,
                                                        std::uint32_t bitrate = 500'000);

}  // namespace ravon::odometry_input
