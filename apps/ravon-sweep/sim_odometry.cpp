#include "sim_odometry.hpp"

#include "drivers/can/wheel_odometry.hpp"
#include "mocks/can/sim_wheel_geometry.hpp"
#include "odometry_input/prior_builder.hpp"

namespace ravon::sweep {
namespace {

hal::SystemTime at(std::int64_t true_ns) {
  return hal::SystemTime{true_ns};
}

}  // namespace

hal::Result<SimOdometry> SimOdometry::create(const mocks::sim::SimWorld& world) {
  const auto& samples = world.wheels().samples();
  const auto& true_ns = world.wheels().true_ns();
  auto history =
      timesync::OdometryHistory::create({.capacity = samples.size() + 1, .max_gap_ns = 100'000'000});
  if (!history) return tl::unexpected(history.error());
  auto odometry = drivers::can::WheelOdometry::create(mocks::can::wheel_geometry_of(world.config().wheels));
  if (!odometry) return tl::unexpected(odometry.error());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    hal::OdometrySample pose = odometry->update(samples[i]);
    pose.stamps.system = at(true_ns[i]);
    if (auto pushed = (*history)->push(pose); !pushed) return tl::unexpected(pushed.error());
  }
  return SimOdometry(std::move(*history));
}

hal::Result<vo::OdometryDelta> SimOdometry::delta(std::int64_t from_ns, std::int64_t to_ns) const {
  const timesync::Lookup a = history_->lookup(at(from_ns));
  const timesync::Lookup b = history_->lookup(at(to_ns));
  for (const auto* l : {&a, &b}) {
    if (l->status != timesync::LookupStatus::kPose) {
      return tl::unexpected(hal::Error{hal::ErrorCode::kInvalidData,
                                       std::string("odometry lookup: ") + timesync::to_string(l->status)});
    }
  }
  return odometry_input::odometry_delta(a, b, to_ns - from_ns);
}

}  // namespace ravon::sweep
