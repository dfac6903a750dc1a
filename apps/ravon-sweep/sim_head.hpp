#pragma once
// The simulated pan/tilt unit through the real chain: its reports as CAN frames (mocks::can::PtuEmitter) ->
// drivers/can PtuDecoder -> the unit's clock mapped onto the simulator's host clock (timesync::ClockMapper)
// -> a timesync head-pose history -> the raw left camera's pose on the vehicle at a frame's exposure middle.
// Unlike the wheels (SimOdometry), the head goes through clock mapping: its timing is what it measures.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>

#include "hal/result.hpp"
#include "mocks/sim/world.hpp"
#include "timesync/head_pose_history.hpp"

namespace ravon::sweep {

// kInterpolated: the joint angles at the exposure's middle; kLastBefore: the unit's last sample before it,
// as stored (the misuse issue 23 measures); kTruth: a control, the simulator's true head pose (no unit).
enum class HeadLookup { kInterpolated, kLastBefore, kTruth };
const char* to_string(HeadLookup lookup);

class SimHead {
 public:
  static hal::Result<SimHead> create(const mocks::sim::SimWorld& world);

  // nullopt where the history has no answer at true time t (kTruth is not answered here).
  std::optional<Eigen::Isometry3d> vehicle_from_camera(std::int64_t true_ns, HeadLookup lookup) const;
  std::uint64_t samples() const { return history_->pushed(); }

 private:
  SimHead(std::unique_ptr<timesync::HeadPoseHistory> history, const hal::PanTiltChain& chain,
          std::int64_t host_epoch_ns)
      : history_(std::move(history)), chain_(chain), host_epoch_ns_(host_epoch_ns) {}

  std::unique_ptr<timesync::HeadPoseHistory> history_;
  hal::PanTiltChain chain_;
  std::int64_t host_epoch_ns_;
};

}  // namespace ravon::sweep
