#pragma once
// Wheel odometry from the encoder DSP on a CAN bus: frames -> DspDecoder -> WheelOdometry.
//
// Stamps: the samples carry the DSP's own time and the host arrival of their first frame, but no mapped
// system time yet (timesync's ClockMapper is not wired in), so they go out stamped with the host arrival
// and /time_health reports the "dsp" clock as not ready.
#include <memory>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/wheel_odometry.hpp"
#include "hal/can_bus.hpp"
#include "odometry_source.hpp"

namespace ravon::odom_node {

class CanSource final : public OdometrySource {
 public:
  // Starts `bus`; kConfig for a geometry the kinematics refuse.
  static hal::Result<std::unique_ptr<CanSource>> create(std::unique_ptr<hal::CanBus> bus,
                                                        const drivers::can::WheelGeometry& geometry);
  ~CanSource() override;

  hal::Result<hal::OdometrySample> next(std::chrono::milliseconds timeout) override;
  drivers::dds::TimeHealth time_health(hal::SystemTime now) const override;
  const drivers::can::DspDecoderStatistics& decoder_statistics() const { return decoder_.statistics(); }

 private:
  CanSource(std::unique_ptr<hal::CanBus> bus, drivers::can::WheelOdometry odometry)
      : bus_(std::move(bus)), odometry_(std::move(odometry)) {}

  std::unique_ptr<hal::CanBus> bus_;
  drivers::can::DspDecoder decoder_;
  drivers::can::WheelOdometry odometry_;
};

}  // namespace ravon::odom_node
