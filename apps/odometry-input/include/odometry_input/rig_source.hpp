#pragma once
// The odometry source a rig file describes (rig::CanConfig): a SocketCAN interface, an SLCAN adapter, or a
// mock bus that plays DSP frames: a recording's can0 stream (can.replay, or the recording the rig's source
// is), or the simulated world's encoder DSP. All of them run through CanSource, so decoding, clock mapping
// and kinematics are the vehicle's own.
#include <cstddef>
#include <memory>
#include <span>

#include "drivers/can/wheel_geometry.hpp"
#include "hal/can.hpp"
#include "hal/result.hpp"
#include "hal/wheels.hpp"
#include "mocks/sim/wheels.hpp"
#include "odometry_input/can_source.hpp"
#include "odometry_input/odometry_feed.hpp"
#include "odometry_input/prior_builder.hpp"
#include "rig/rig_config.hpp"

namespace ravon::odometry_input {

struct RigSource {
  std::unique_ptr<CanSource> source;  // null: the rig has no odometry (can.backend: none)
  // A finite source (a played recording or simulation): how many samples it holds at most, so that the
  // history can keep all of them while the VO catches up. 0 for a live bus.
  std::size_t finite_samples = 0;
};

// `world_wheels` is the simulated world's DSP, used when the rig's source is the simulation and its CAN
// backend is mock without replay; it must outlive nothing (its samples are copied onto the bus).
hal::Result<RigSource> make_rig_source(const rig::RigConfig& rig,
                                       const mocks::sim::WheelSimulator* world_wheels = nullptr);

// The feed and prior settings a rig file gives: the DSP clock's history size for a finite source, the
// prior's filter.odometry_uncertainty; the rest defaults.
FeedConfig feed_config_of(const RigSource& source);
PriorConfig prior_config_of(const rig::RigConfig& rig);

// DSP frames on a mock bus that plays them as fast as they are received, then ends (kEndOfStream).
hal::Result<std::unique_ptr<CanSource>> replay_source(std::span<const hal::CanFrame> frames,
                                                      const drivers::can::WheelGeometry& geometry,
                                                      const timesync::ClockMapperConfig& clock,
                                                      const drivers::can::DspDecoderConfig& decoder = {});
// The simulated DSP's wheel samples put on a mock bus as the DSP's frames (mocks::can::simulated_vehicle_bus
// at `bitrate`), then played like replay_source. Stamps: the simulator's host clock (host_epoch + true time).
hal::Result<std::unique_ptr<CanSource>> sim_dsp_source(std::span<const hal::WheelSample> samples,
                                                       const drivers::can::WheelGeometry& geometry,
                                                       const timesync::ClockMapperConfig& clock,
                                                       std::uint32_t bitrate = 500'000);

}  // namespace ravon::odometry_input
