#pragma once
// The simulated world's encoder DSP for ravon-odom-node --source sim: the same wheel samples that
// mocks::sim::SimWorld makes for a scenario and seed (without rendering anything), as DSP frames through the
// real decoder, clock mapping and kinematics (odometry_input::sim_dsp_source), played at `speed` times real
// time. Stamped on the simulator's host clock (host_epoch + true time), so that a VO on the same world's
// frames looks them up at its frames' times. `start_s` skips the drive before it, as a node started late
// (or restarted) would: its odometry starts at the identity there.
#include <memory>

#include "mocks/sim/config.hpp"
#include "mocks/sim/terrain.hpp"
#include "mocks/sim/trajectory.hpp"
#include "mocks/sim/wheels.hpp"
#include "odometry_input/can_source.hpp"

namespace ravon::odom_node {

struct SimSourceConfig {
  mocks::sim::SimConfig world;  // scenario, seed, wheels, host clock epoch
  double speed = 1;             // playback rate against real time
  double start_s = 0;           // true time of the first sample played
  timesync::ClockMapperConfig clock;
};

class SimSource final : public odometry_input::OdometrySource {
 public:
  static hal::Result<std::unique_ptr<SimSource>> create(const SimSourceConfig& config);

  // kEndOfStream after the drive's last sample.
  hal::Result<hal::OdometrySample> next(std::chrono::milliseconds timeout) override;
  drivers::dds::TimeHealth time_health(hal::SystemTime now) const override { return dsp_->time_health(now); }

 private:
  SimSource(const SimSourceConfig& config, std::unique_ptr<odometry_input::CanSource> dsp)
      : config_(config), dsp_(std::move(dsp)) {}

  SimSourceConfig config_;
  std::unique_ptr<odometry_input::CanSource> dsp_;
  std::optional<hal::OdometrySample> pending_;  // taken from the DSP, not due yet
  std::optional<std::int64_t> first_stamp_ns_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace ravon::odom_node
