#include "sim_head.hpp"

#include <chrono>

#include "mocks/can/frame_timing.hpp"
#include "odometry_input/head_source.hpp"
#include "timesync/head_kinematics.hpp"

namespace ravon::sweep {
namespace {

// What the unit's first frame takes from its sampling to its host stamp: the link's latency and the frame on
// the wire at 500 kbit/s (mocks::can::PtuEmitter). Calibrated once per unit on a vehicle, configured here.
constexpr std::int64_t kFrameOnWireNs = mocks::can::classic_frame_time_ns(500'000);

}  // namespace

const char* to_string(HeadLookup lookup) {
  switch (lookup) {
    case HeadLookup::kInterpolated:
      return "interpolated";
    case HeadLookup::kLastBefore:
      return "last-before";
    case HeadLookup::kTruth:
      return "truth";
  }
  return "unknown";
}

hal::Result<SimHead> SimHead::create(const mocks::sim::SimWorld& world) {
  const mocks::sim::HeadSimulator& head = world.head();
  timesync::ClockMapperConfig clock;
  clock.transport_latency_ns = head.config().latency_ns + kFrameOnWireNs;
  auto source = odometry_input::sim_ptu_source(head.samples(), clock);
  if (!source) return tl::unexpected(source.error());
  auto history = timesync::HeadPoseHistory::create({.capacity = head.samples().size() + 1});
  if (!history) return tl::unexpected(history.error());
  for (;;) {
    auto sample = (*source)->next(std::chrono::milliseconds(1000));
    if (!sample) {
      if (sample.error().code == hal::ErrorCode::kEndOfStream) break;
      return tl::unexpected(sample.error());
    }
    if (auto pushed = (*history)->push(*sample); !pushed) return tl::unexpected(pushed.error());
  }
  if ((*history)->pushed() != head.samples().size()) {
    return tl::unexpected(hal::Error{hal::ErrorCode::kInvalidData,
                                     "sim head: " + std::to_string((*history)->pushed()) + " of " +
                                         std::to_string(head.samples().size()) + " samples came through"});
  }
  return SimHead(std::move(*history), world.head_chain(), world.config().camera_clock.host_epoch_ns);
}

std::optional<Eigen::Isometry3d> SimHead::vehicle_from_camera(std::int64_t true_ns, HeadLookup lookup) const {
  const hal::SystemTime t{host_epoch_ns_ + true_ns};
  if (lookup == HeadLookup::kTruth) return std::nullopt;
  if (lookup == HeadLookup::kInterpolated) return timesync::vehicle_from_camera(chain_, history_->lookup(t));
  const auto sample = history_->last_before(t);
  if (!sample) return std::nullopt;
  return timesync::vehicle_from_camera(chain_, sample->pan_rad, sample->tilt_rad);
}

}  // namespace ravon::sweep
