#pragma once
// The simulated world's wheel odometry through the real chain: the simulator's encoder DSP samples ->
// drivers/can wheel kinematics -> a timesync odometry history -> the pose delta between two frame times
// in the vehicle frame, as vo takes it. The sweep stamps both samples and frames with the simulator's true
// time, so clock mapping is not part of what it measures.
#include <memory>

#include "hal/result.hpp"
#include "mocks/sim/world.hpp"
#include "timesync/odometry_history.hpp"
#include "vo/odometry_delta.hpp"

namespace ravon::sweep {

class SimOdometry {
 public:
  static hal::Result<SimOdometry> create(const mocks::sim::SimWorld& world);

  // The delta from the vehicle at from_ns to the vehicle at to_ns (true times).
  hal::Result<vo::OdometryDelta> delta(std::int64_t from_ns, std::int64_t to_ns) const;

 private:
  explicit SimOdometry(std::unique_ptr<timesync::OdometryHistory> history) : history_(std::move(history)) {}
  std::unique_ptr<timesync::OdometryHistory> history_;
};

}  // namespace ravon::sweep
