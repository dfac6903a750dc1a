#pragma once
// Wheel odometry from the encoder DSP on a CAN bus: frames -> DspDecoder -> ClockMapper (the DSP's clock
// onto system time, DESIGN.md step 9) -> WheelOdometry. /time_health reports the mapping as clock "dsp".
#include <memory>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/wheel_odometry.hpp"
#include "hal/can_bus.hpp"
#include "odometry_input/odometry_source.hpp"
#include "timesync/clock_mapper.hpp"

namespace ravon::odometry_input {

class CanSource final : public OdometrySource {
 public:
  // Starts `bus`; kConfig for a geometry the kinematics or a clock configuration the mapper refuse.
  static hal::Result<std::unique_ptr<CanSource>> create(std::unique_ptr<hal::CanBus> bus,
                                                        const drivers::can::WheelGeometry& geometry,
                                                        const timesync::ClockMapperConfig& clock,
                                                        const drivers::can::DspDecoderConfig& decoder = {});
  ~CanSource() override;

  // kInvalidData for a sample whose DSP time the mapper refused (the error says why); the next one may do.
  hal::Result<hal::OdometrySample> next(std::chrono::milliseconds timeout) override;
  drivers::dds::TimeHealth time_health(hal::SystemTime now) const override;
  const drivers::can::DspDecoderStatistics& decoder_statistics() const { return decoder_.statistics(); }

 private:
  CanSource(std::unique_ptr<hal::CanBus> bus, const drivers::can::DspDecoderConfig& decoder,
            drivers::can::WheelOdometry odometry, timesync::ClockMapper mapper)
      : bus_(std::move(bus)), decoder_(decoder), odometry_(std::move(odometry)), mapper_(std::move(mapper)) {}

  std::unique_ptr<hal::CanBus> bus_;
  drivers::can::DspDecoder decoder_;
  drivers::can::WheelOdometry odometry_;
  timesync::ClockMapper mapper_;
  timesync::MappedTime last_mapped_;
};

}  // namespace ravon::odometry_input
