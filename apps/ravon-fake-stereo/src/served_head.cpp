#include "fake_stereo/served_head.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/can/frame_fields.hpp"

namespace ravon::fake_stereo {
namespace {

namespace ptu = drivers::can::ptu;
using mocks::sim::HeadCommandMode;
using mocks::sim::HeadCommandOutcome;
using mocks::sim::kRadPerDeg;

HeadCommandMode mode_of(ptu::CommandMode mode) {
  switch (mode) {
    case ptu::CommandMode::kPosition:
      return HeadCommandMode::kPosition;
    case ptu::CommandMode::kVelocity:
      return HeadCommandMode::kVelocity;
    case ptu::CommandMode::kStop:
      break;
  }
  return HeadCommandMode::kStop;
}

ptu::CommandResult result_of(HeadCommandOutcome outcome) {
  switch (outcome) {
    case HeadCommandOutcome::kAccepted:
      return ptu::CommandResult::kAccepted;
    case HeadCommandOutcome::kBeyondJointLimits:
      return ptu::CommandResult::kBeyondJointLimits;
    case HeadCommandOutcome::kRateTooHigh:
      break;
  }
  return ptu::CommandResult::kRateTooHigh;
}

}  // namespace

ServedHead::ServedHead(std::uint64_t seed, const mocks::sim::HeadConfig& config, std::int64_t first_ns,
                       std::int64_t cycle_ns)
    : motion_(seed, config),
      reporter_(seed, config, 0),
      rate_hz_(config.rate_hz),
      first_ns_(first_ns),
      cycle_ns_(cycle_ns) {}

std::uint64_t ServedHead::first_index_at(std::int64_t unit_ns) const {
  // The unit's clock runs within a few hundred ppm of true time: start just before and step on.
  const double estimate = std::floor(static_cast<double>(unit_ns) * 1e-9 * rate_hz_) - 2;
  auto index = static_cast<std::uint64_t>(std::max(0.0, estimate));
  while (due_ns(index) < unit_ns) ++index;
  return index;
}

std::int64_t ServedHead::motion_ns(std::int64_t unit_ns) const {
  if (commanded_shift_ns_) return unit_ns + *commanded_shift_ns_;
  return first_ns_ + ((unit_ns % cycle_ns_) + cycle_ns_) % cycle_ns_;
}

std::array<hal::CanFrame, 2> ServedHead::sample(std::uint64_t index) {
  const hal::HeadJointSample sample = reporter_.report(index, motion_.at(motion_ns(due_ns(index))));
  const auto counter = static_cast<std::uint8_t>(sample.sequence);
  return {ptu::encode(ptu::JointAnglesFrame{ptu::radians_to_raw(sample.pan_rad),
                                            ptu::radians_to_raw(sample.tilt_rad), sample.status, counter}),
          ptu::encode(ptu::TimeStampFrame{drivers::can::wrapping_microseconds(sample.stamps.device),
                                          command_counter_, command_result_, counter})};
}

void ServedHead::on_host_frame(const hal::CanFrame& frame, std::uint64_t index) {
  if (frame.id != ptu::kCommandId) {
    ++statistics_.foreign_frames;
    return;
  }
  const auto command = ptu::decode_command(frame);
  if (!command && command.error() != ptu::Rejection::kUnknownMode) {
    ++statistics_.refused_frames;
    return;
  }
  ++statistics_.commands;
  // An unknown mode passed the frame's checks: its counter is sound.
  command_counter_ = command ? command->counter
                             : static_cast<std::uint8_t>(drivers::can::read_bits(
                                   frame.data.data(), drivers::can::kCounterStartBit, 8));
  command_result_ = command ? apply(*command, due_ns(index)) : ptu::CommandResult::kUnknownMode;
}

ptu::CommandResult ServedHead::apply(const ptu::CommandFrame& command, std::int64_t unit_ns) {
  const std::int64_t motion_time = motion_ns(unit_ns);
  const HeadCommandOutcome outcome =
      motion_.command(motion_time, mode_of(command.mode), ptu::degrees_from_raw(command.pan) * kRadPerDeg,
                      ptu::degrees_from_raw(command.tilt) * kRadPerDeg);
  if (outcome == HeadCommandOutcome::kAccepted && !commanded_shift_ns_) {
    commanded_shift_ns_ = motion_time - unit_ns;
  }
  return result_of(outcome);
}

hal::Result<ServedHead> sim_served_head(const SourceOptions& options, std::size_t frames) {
  auto world = create_sim_world(options);
  if (!world) return tl::unexpected(world.error());
  const mocks::sim::SimWorld& sim = **world;
  if (frames < 2 || options.first_frame + frames > sim.frame_count()) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "the simulated pan/tilt unit needs at least two served frames");
  }
  const std::int64_t first_ns = sim.frame_true_ns(options.first_frame);
  const std::int64_t last_ns = sim.frame_true_ns(options.first_frame + frames - 1);
  const std::int64_t frame_period_ns = (last_ns - first_ns) / static_cast<std::int64_t>(frames - 1);
  return ServedHead(sim.config().seed, sim.config().head, first_ns,
                    frame_period_ns * static_cast<std::int64_t>(frames));
}

}  // namespace ravon::fake_stereo
