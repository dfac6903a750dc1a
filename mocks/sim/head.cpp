#include "mocks/sim/head.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "drivers/can/ptu_protocol.hpp"
#include "mocks/sim/world.hpp"

namespace ravon::mocks::sim {
namespace {

constexpr double kQuantumRad = 0.01 * kRadPerDeg;  // the protocol's resolution
constexpr double kMovingRadPerS = 0.01 * kRadPerDeg;

Eigen::Isometry3d translation(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

// From `from` toward `to` by at most `step` (>= 0).
double toward(double from, double to, double step) {
  return std::abs(to - from) <= step ? to : from + std::copysign(step, to - from);
}

// A joint moving from `start` toward `target` at `rate` since `elapsed_s`, and its rate now.
std::pair<double, double> move(double start, double target, double rate, double elapsed_s) {
  const double position = toward(start, target, rate * elapsed_s);
  return {position, position == target ? 0.0 : std::copysign(rate, target - start)};
}

}  // namespace

const char* to_string(HeadProfile profile) {
  switch (profile) {
    case HeadProfile::kFixed:
      return "fixed";
    case HeadProfile::kSinusoid:
      return "sinusoid";
    case HeadProfile::kSteps:
      return "steps";
    case HeadProfile::kHeld:
      return "held";
  }
  return "unknown";
}

hal::Result<HeadProfile> head_profile_from_name(std::string_view name) {
  for (HeadProfile profile : kAllHeadProfiles)
    if (name == to_string(profile)) return profile;
  return hal::make_error(hal::ErrorCode::kConfig, "sim config: head profile '" + std::string(name) +
                                                      "' is unknown (choose fixed, sinusoid, steps or held)");
}

std::vector<std::string> head_profile_names() {
  std::vector<std::string> names;
  for (HeadProfile profile : kAllHeadProfiles) names.emplace_back(to_string(profile));
  return names;
}

hal::PanTiltChain sim_head_chain(const RigConfig& rig, const HeadConfig& head) {
  Eigen::Matrix3d axes;  // the camera's x (right), y (down), z (forward) in the vehicle frame
  axes << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d tilt_from_camera = translation(0, rig.baseline_m / 2, 0);
  tilt_from_camera.linear() =
      axes * Eigen::AngleAxisd(-rig.camera_pitch_down_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  hal::PanTiltChain chain;
  chain.vehicle_from_base = to_rigid_transform(
      translation(rig.camera_forward_m, 0, rig.camera_height_m - head.pan_axis_below_camera_m));
  chain.pan_axis = {0, 0, 1};
  chain.pan_from_tilt_joint = to_rigid_transform(translation(0, 0, head.pan_axis_below_camera_m));
  chain.tilt_axis = {0, 1, 0};
  chain.tilt_from_camera = to_rigid_transform(tilt_from_camera);
  chain.pan_min_rad = -head.pan_limit_rad;
  chain.pan_max_rad = head.pan_limit_rad;
  chain.tilt_min_rad = -head.tilt_limit_rad;
  chain.tilt_max_rad = head.tilt_limit_rad;
  return chain;
}

HeadMotion::HeadMotion(std::uint64_t seed, const HeadConfig& config) : config_(config), seed_(seed) {}

JointAngles HeadMotion::scripted(std::int64_t true_ns) const {
  const double t = static_cast<double>(true_ns) * 1e-9;
  JointAngles angles;
  switch (config_.profile) {
    case HeadProfile::kFixed:
      break;
    case HeadProfile::kHeld:
      angles.pan_rad = config_.pan_amplitude_rad;
      angles.tilt_rad = config_.tilt_amplitude_rad;
      break;
    case HeadProfile::kSinusoid: {
      const double wp = 2 * std::numbers::pi * config_.pan_frequency_hz;
      const double wt = 2 * std::numbers::pi * config_.tilt_frequency_hz;
      angles.pan_rad = config_.pan_amplitude_rad * std::sin(wp * t);
      angles.pan_rate_rad_s = config_.pan_amplitude_rad * wp * std::cos(wp * t);
      angles.tilt_rad = config_.tilt_amplitude_rad * std::sin(wt * t);
      angles.tilt_rate_rad_s = config_.tilt_amplitude_rad * wt * std::cos(wt * t);
      break;
    }
    case HeadProfile::kSteps: {
      // Step k starts at k * period, from target k - 1 (the first from 0, 0), toward target k.
      if (t < 0) break;  // the first move starts with the drive
      const auto step = static_cast<std::uint64_t>(std::floor(t / config_.step_period_s));
      const auto target = [&](std::uint64_t k) -> std::pair<double, double> {
        if (k == 0) return {0, 0};
        Rng rng(seed_, Stream::kHeadSteps, k);
        const double pan = rng.uniform(-config_.pan_amplitude_rad, config_.pan_amplitude_rad);
        return {pan, rng.uniform(-config_.tilt_amplitude_rad, config_.tilt_amplitude_rad)};
      };
      const auto [from_pan, from_tilt] = target(step);
      const auto [to_pan, to_tilt] = target(step + 1);
      const double elapsed = t - static_cast<double>(step) * config_.step_period_s;
      std::tie(angles.pan_rad, angles.pan_rate_rad_s) =
          move(from_pan, to_pan, config_.max_rate_rad_s, elapsed);
      std::tie(angles.tilt_rad, angles.tilt_rate_rad_s) =
          move(from_tilt, to_tilt, config_.max_rate_rad_s, elapsed);
      break;
    }
  }
  return angles;
}

JointAngles HeadMotion::commanded_at(const Command& command, std::int64_t true_ns) const {
  const double elapsed = static_cast<double>(std::max<std::int64_t>(0, true_ns - command.true_ns)) * 1e-9;
  JointAngles angles = command.start;
  switch (command.mode) {
    case HeadCommandMode::kStop:
      angles.pan_rate_rad_s = angles.tilt_rate_rad_s = 0;
      break;
    case HeadCommandMode::kPosition:
      std::tie(angles.pan_rad, angles.pan_rate_rad_s) =
          move(command.start.pan_rad, command.pan, config_.max_rate_rad_s, elapsed);
      std::tie(angles.tilt_rad, angles.tilt_rate_rad_s) =
          move(command.start.tilt_rad, command.tilt, config_.max_rate_rad_s, elapsed);
      break;
    case HeadCommandMode::kVelocity: {
      // At the rate until the joint's limit, then held there.
      const auto joint = [&](double start, double rate, double limit) -> std::pair<double, double> {
        const double target = rate > 0 ? limit : rate < 0 ? -limit : start;
        return move(start, target, std::abs(rate), elapsed);
      };
      std::tie(angles.pan_rad, angles.pan_rate_rad_s) =
          joint(command.start.pan_rad, command.pan, config_.pan_limit_rad);
      std::tie(angles.tilt_rad, angles.tilt_rate_rad_s) =
          joint(command.start.tilt_rad, command.tilt, config_.tilt_limit_rad);
      break;
    }
  }
  return angles;
}

JointAngles HeadMotion::at(std::int64_t true_ns) const {
  if (command_ && true_ns >= command_->true_ns) return commanded_at(*command_, true_ns);
  return scripted(true_ns);
}

HeadCommandOutcome HeadMotion::command(std::int64_t true_ns, HeadCommandMode mode, double pan, double tilt) {
  if (mode == HeadCommandMode::kPosition &&
      (std::abs(pan) > config_.pan_limit_rad || std::abs(tilt) > config_.tilt_limit_rad))
    return HeadCommandOutcome::kBeyondJointLimits;
  if (mode == HeadCommandMode::kVelocity &&
      (std::abs(pan) > config_.max_rate_rad_s || std::abs(tilt) > config_.max_rate_rad_s))
    return HeadCommandOutcome::kRateTooHigh;
  command_ = Command{true_ns, at(true_ns), mode, pan, tilt};
  return HeadCommandOutcome::kAccepted;
}

HeadReporter::HeadReporter(std::uint64_t seed, const HeadConfig& config, std::int64_t host_epoch_ns)
    : config_(config),
      clock_{config.clock_offset_us, config.clock_skew_ppm, 1'000'000, 32},
      host_epoch_ns_(host_epoch_ns),
      period_us_(static_cast<std::uint64_t>(std::llround(1e6 / config.rate_hz))),
      noise_(seed, Stream::kHeadNoise),
      jitter_(seed, Stream::kHeadJitter) {}

std::uint64_t HeadReporter::counter_of(std::uint64_t index) const {
  return config_.clock_offset_us + static_cast<std::uint64_t>(config_.first_sample_us) + index * period_us_;
}

std::int64_t HeadReporter::measured_true_ns(std::uint64_t index) const {
  return static_cast<std::int64_t>(std::llround(clock_.true_ns_at(counter_of(index)))) - config_.stamp_lag_ns;
}

hal::HeadJointSample HeadReporter::report(std::uint64_t index, const JointAngles& angles) {
  const auto stamped_ns = static_cast<std::int64_t>(std::llround(clock_.true_ns_at(counter_of(index))));
  const std::int64_t arrival =
      std::max(host_epoch_ns_ + stamped_ns + config_.latency_ns +
                   static_cast<std::int64_t>(jitter_.exponential(config_.jitter_mean_ns)),
               previous_arrival_ns_ + 1);
  previous_arrival_ns_ = arrival;
  const auto reported = [&](double angle) {
    return kQuantumRad * std::round((angle + noise_.normal(config_.angle_noise_rad)) / kQuantumRad);
  };
  hal::HeadJointSample sample;
  sample.stamps.device = clock_.wrap(counter_of(index));
  sample.stamps.host_arrival = hal::HostTime{arrival};
  sample.sequence = static_cast<std::uint32_t>(index);
  sample.pan_rad = reported(angles.pan_rad);
  sample.tilt_rad = reported(angles.tilt_rad);
  if (std::abs(angles.pan_rate_rad_s) > kMovingRadPerS || std::abs(angles.tilt_rate_rad_s) > kMovingRadPerS)
    sample.status |= drivers::can::ptu::kMoving;
  if (std::abs(angles.pan_rad) >= config_.pan_limit_rad - 1e-9 ||
      std::abs(angles.tilt_rad) >= config_.tilt_limit_rad - 1e-9)
    sample.status |= drivers::can::ptu::kAtLimit;
  return sample;
}

HeadSimulator::HeadSimulator(std::uint64_t seed, const HeadConfig& config, std::int64_t duration_ns,
                             std::int64_t host_epoch_ns)
    : config_(config), motion_(seed, config) {
  HeadReporter reporter(seed, config, host_epoch_ns);
  clock_ = reporter.clock();
  for (std::uint64_t i = 0;; ++i) {
    const std::int64_t t = reporter.measured_true_ns(i);
    if (t > duration_ns) break;
    samples_.push_back(reporter.report(i, motion_.at(t)));
    true_ns_.push_back(t);
  }
}

}  // namespace ravon::mocks::sim
