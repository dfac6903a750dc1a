#pragma once
// The simulated pan/tilt unit that carries the stereo head (issue 23).
//  - HeadMotion: the true joint angles over time, from a scripted profile until the first command, then
//    as the commands drive them (position moves and velocity at up to the unit's rate, stop), always within
//    the unit's joint limits.
//  - HeadReporter: what the unit sends for the true angles at a time: its own free-running 32-bit
//    microsecond clock (offset and skew, hal::DeviceTime{1e6 ticks/s, 32 bits}), the angles with Gaussian
//    noise and quantised to the protocol's 0.01 degree, the moving and at-limit flags, and a host arrival
//    stamp (latency plus exponential jitter).
//  - HeadSimulator: the scripted profile's reports over a whole drive, as WheelSimulator has the DSP's.
//  - sim_head_chain: the unit's kinematic chain on the simulated vehicle; at pan = tilt = 0 its camera is
//    exactly the fixed camera of RigConfig.
#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hal/head.hpp"
#include "hal/pan_tilt_chain.hpp"
#include "hal/result.hpp"
#include "mocks/sim/clocks.hpp"
#include "mocks/sim/random.hpp"

namespace ravon::mocks::sim {

struct RigConfig;

// kFixed: the head stays at 0, 0. kSinusoid: pan and tilt swing about 0 with their amplitudes and
// frequencies. kSteps: every step_period_s the head moves to a new target (seeded, within the
// amplitudes) at max_rate, and holds it. kHeld: the head stays at its pan and tilt amplitudes, pointed to
// one side for the whole drive (the control that tells looking sideways from moving).
enum class HeadProfile { kFixed, kSinusoid, kSteps, kHeld };
inline constexpr std::array kAllHeadProfiles{HeadProfile::kFixed, HeadProfile::kSinusoid, HeadProfile::kSteps,
                                             HeadProfile::kHeld};
const char* to_string(HeadProfile profile);
hal::Result<HeadProfile> head_profile_from_name(std::string_view name);  // "fixed", "sinusoid", ...
std::vector<std::string> head_profile_names();                           // for a command line's choices

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

struct HeadConfig {
  HeadProfile profile = HeadProfile::kFixed;
  double pan_amplitude_rad = 30 * kRadPerDeg;
  double pan_frequency_hz = 0.2;
  double tilt_amplitude_rad = 0;
  double tilt_frequency_hz = 0.1;
  double step_period_s = 3;
  double max_rate_rad_s = 60 * kRadPerDeg;  // moves and velocity commands
  // The unit's range: hal::PanTiltChain's defaults.
  double pan_limit_rad = 45 * kRadPerDeg;
  double tilt_limit_rad = 15 * kRadPerDeg;
  double rate_hz = 100;  // samples, on the unit's own clock
  double angle_noise_rad = 0.005 * kRadPerDeg;
  std::uint64_t clock_offset_us = 3'000'000'000;  // unit counter at true time 0 (wraps 2^32 after ~21 min)
  // The unit's first sample, on its own clock, relative to true time 0: it runs before the cameras, and out
  // of step with them (each frame's exposure middle falls halfway between two of its samples).
  std::int64_t first_sample_us = -995'000;
  double clock_skew_ppm = 80;
  std::int64_t latency_ns = 1'000'000;
  double jitter_mean_ns = 300'000;
  // A timing error on purpose: the unit stamps each sample with the time this long after the angles it
  // carries were measured (a latency inside the unit that no clock mapping can see).
  std::int64_t stamp_lag_ns = 0;
  // The chain: the pan axis stands this far below the camera's centre, the tilt axis through it.
  double pan_axis_below_camera_m = 0.12;
};

// Checks every value; the error names the key ("head.rate_hz") and what is wrong.
hal::Status validate(const HeadConfig& config);

// The chain the simulated unit has on the simulated vehicle (hal/pan_tilt_chain.hpp): base under the
// camera, pan about the vehicle's z, tilt about the camera's x axis (positive tilts the view down), the
// config's limits.
hal::PanTiltChain sim_head_chain(const RigConfig& rig, const HeadConfig& head);

struct JointAngles {
  double pan_rad = 0;
  double tilt_rad = 0;
  double pan_rate_rad_s = 0;
  double tilt_rate_rad_s = 0;
};

enum class HeadCommandMode { kPosition, kVelocity, kStop };
enum class HeadCommandOutcome { kAccepted, kBeyondJointLimits, kRateTooHigh };

class HeadMotion {
 public:
  HeadMotion(std::uint64_t seed, const HeadConfig& config);

  // The true angles at true time t. Times must not go back past the last command.
  JointAngles at(std::int64_t true_ns) const;
  // A command takes effect at true time t (>= every earlier command's). Position: targets within the
  // limits, reached at max rate; velocity: rates up to max rate, held until a limit; stop: hold.
  HeadCommandOutcome command(std::int64_t true_ns, HeadCommandMode mode, double pan, double tilt);
  bool commanded() const { return command_.has_value(); }

 private:
  struct Command {
    std::int64_t true_ns = 0;
    JointAngles start;
    HeadCommandMode mode = HeadCommandMode::kStop;
    double pan = 0, tilt = 0;
  };
  JointAngles scripted(std::int64_t true_ns) const;
  JointAngles commanded_at(const Command& command, std::int64_t true_ns) const;

  HeadConfig config_;
  std::uint64_t seed_;
  std::optional<Command> command_;
};

class HeadReporter {
 public:
  HeadReporter(std::uint64_t seed, const HeadConfig& config, std::int64_t host_epoch_ns);

  // The unit's sample number `index` (increasing from call to call) for the true angles at
  // measured_true_ns(index). It is stamped stamp_lag_ns later than that, on the unit's clock.
  hal::HeadJointSample report(std::uint64_t index, const JointAngles& angles);
  // The true time of the angles sample `index` carries.
  std::int64_t measured_true_ns(std::uint64_t index) const;
  const DeviceClock& clock() const { return clock_; }

 private:
  std::uint64_t counter_of(std::uint64_t index) const;

  HeadConfig config_;
  DeviceClock clock_;
  std::int64_t host_epoch_ns_;
  std::uint64_t period_us_;
  Rng noise_, jitter_;
  std::int64_t previous_arrival_ns_ = 0;
};

class HeadSimulator {
 public:
  HeadSimulator(std::uint64_t seed, const HeadConfig& config, std::int64_t duration_ns,
                std::int64_t host_epoch_ns);

  const HeadConfig& config() const { return config_; }
  JointAngles at(std::int64_t true_ns) const { return motion_.at(true_ns); }
  // All reports of the drive, in time order, and the true time of each one's angles.
  const std::vector<hal::HeadJointSample>& samples() const { return samples_; }
  const std::vector<std::int64_t>& true_ns() const { return true_ns_; }
  const DeviceClock& clock() const { return clock_; }

 private:
  HeadConfig config_;
  HeadMotion motion_;
  DeviceClock clock_;
  std::vector<hal::HeadJointSample> samples_;
  std::vector<std::int64_t> true_ns_;
};

}  // namespace ravon::mocks::sim
