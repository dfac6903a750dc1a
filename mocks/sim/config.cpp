#include "mocks/sim/config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace ravon::mocks::sim {
namespace {

hal::Status refuse(const std::string& key, const std::string& what) {
  return hal::make_error(hal::ErrorCode::kConfig, "sim config: " + key + " " + what);
}

bool power_of_two(int value) {
  return value > 0 && (value & (value - 1)) == 0;
}

}  // namespace

const char* to_string(Scenario scenario) {
  switch (scenario) {
    case Scenario::kTrack20:
      return "track20";
    case Scenario::kLoop:
      return "loop";
    case Scenario::kStop:
      return "stop";
    case Scenario::kSlip:
      return "slip";
  }
  return "unknown";
}

hal::Result<Scenario> scenario_from_name(std::string_view name) {
  for (Scenario scenario : {Scenario::kTrack20, Scenario::kLoop, Scenario::kStop, Scenario::kSlip})
    if (name == to_string(scenario)) return scenario;
  return hal::make_error(hal::ErrorCode::kConfig, "sim config: scenario '" + std::string(name) +
                                                      "' is unknown (choose track20, loop, stop or slip)");
}

hal::Status validate(const SimConfig& config) {
  const RigConfig& rig = config.rig;
  if (rig.width < 16 || rig.height < 16 || rig.width > 8192 || rig.height > 8192)
    return refuse("rig.width/rig.height", "must be 16..8192 pixels");
  if (!(rig.fx > 0) || !(rig.fy > 0)) return refuse("rig.fx/rig.fy", "must be positive");
  if (rig.cx < 0 || rig.cx > rig.width - 1 || rig.cy < 0 || rig.cy > rig.height - 1)
    return refuse("rig.cx/rig.cy", "must lie inside the image");
  if (!(rig.baseline_m > 0) || rig.baseline_m > 5) return refuse("rig.baseline_m", "must be in (0, 5] m");
  for (double k : rig.distortion)
    if (!std::isfinite(k) || std::abs(k) > 1.0)
      return refuse("rig.distortion", "coefficients must be within +-1");
  if (!(rig.frame_rate_hz > 0) || rig.frame_rate_hz > 200)
    return refuse("rig.frame_rate_hz", "must be in (0, 200]");
  if (rig.camera_height_m < 0.2 || rig.camera_height_m > 5)
    return refuse("rig.camera_height_m", "must be 0.2..5 m");
  if (std::abs(rig.camera_pitch_down_rad) > 0.8)
    return refuse("rig.camera_pitch_down_rad", "must be within +-0.8");
  if (config.disturbers.coverage < 0 || config.disturbers.coverage > 0.9)
    return refuse("disturbers.coverage", "must be in [0, 0.9]");
  const SensorConfig& sensor = config.sensor;
  if (sensor.noise_sigma < 0 || sensor.noise_sigma > 50) return refuse("sensor.noise_sigma", "must be 0..50");
  if (sensor.gain_drift < 0 || sensor.gain_drift >= 0.5)
    return refuse("sensor.gain_drift", "must be in [0, 0.5)");
  if (!(sensor.gain_drift_period_s > 0)) return refuse("sensor.gain_drift_period_s", "must be positive");
  if (sensor.exposure_jumps < 0 || sensor.exposure_jumps > 100)
    return refuse("sensor.exposure_jumps", "must be 0..100");
  if (sensor.exposure_jump_max < 0 || sensor.exposure_jump_max >= 0.9)
    return refuse("sensor.exposure_jump_max", "must be in [0, 0.9)");
  if (sensor.motion_blur_samples < 1 || sensor.motion_blur_samples > 32)
    return refuse("sensor.motion_blur_samples", "must be 1..32");
  if (sensor.exposure_time_s < 0 || sensor.exposure_time_s * rig.frame_rate_hz > 1)
    return refuse("sensor.exposure_time_s", "must be 0..one frame period");
  const CameraClockConfig& camera = config.camera_clock;
  if (std::abs(camera.skew_ppm) > 100) return refuse("camera_clock.skew_ppm", "must be within +-100 ppm");
  if (camera.offset_ns < 0) return refuse("camera_clock.offset_ns", "must not be negative");
  if (camera.latency_ns < 0 || camera.jitter_mean_ns < 0)
    return refuse("camera_clock.latency_ns/jitter_mean_ns", "must not be negative");
  const WheelConfig& wheels = config.wheels;
  if (!(wheels.wheel_radius_m > 0.01) || wheels.wheel_radius_m > 2)
    return refuse("wheels.wheel_radius_m", "must be 0.01..2 m");
  if (wheels.ticks_per_revolution < 1) return refuse("wheels.ticks_per_revolution", "must be at least 1");
  if (!(wheels.wheelbase_m > 0) || !(wheels.track_m > 0))
    return refuse("wheels.wheelbase_m/track_m", "must be positive");
  if (!(wheels.rate_hz > 0) || wheels.rate_hz > 10'000)
    return refuse("wheels.rate_hz", "must be in (0, 10000]");
  if (std::abs(wheels.clock_skew_ppm) > 1000)
    return refuse("wheels.clock_skew_ppm", "must be within +-1000 ppm");
  if (wheels.speed_noise < 0 || wheels.speed_noise > 0.5)
    return refuse("wheels.speed_noise", "must be 0..0.5");
  if (wheels.steering_noise_rad < 0 || wheels.steering_quantum_rad < 0)
    return refuse("wheels.steering_noise_rad/steering_quantum_rad", "must not be negative");
  if (wheels.latency_ns < 0 || wheels.jitter_mean_ns < 0)
    return refuse("wheels.latency_ns/jitter_mean_ns", "must not be negative");
  const SceneConfig& scene = config.scene;
  if (!power_of_two(scene.terrain_texture_size) || scene.terrain_texture_size < 64 ||
      scene.terrain_texture_size > 8192)
    return refuse("scene.terrain_texture_size", "must be a power of two in 64..8192");
  if (!power_of_two(scene.atlas_size) || scene.atlas_size < 256 || scene.atlas_size > 8192)
    return refuse("scene.atlas_size", "must be a power of two in 256..8192");
  if (scene.terrain_cell_m < 0.1 || scene.terrain_cell_m > 5)
    return refuse("scene.terrain_cell_m", "must be 0.1..5 m");
  if (scene.margin_m < 5 || scene.margin_m > 500) return refuse("scene.margin_m", "must be 5..500 m");
  return validate(config.head);
}

hal::Status validate(const HeadConfig& head) {
  const auto within = [](double value, double low, double high) { return value >= low && value <= high; };
  if (!within(head.pan_limit_rad, 0, std::numbers::pi) ||
      !within(head.tilt_limit_rad, 0, std::numbers::pi / 2))
    return refuse("head.pan_limit_rad/tilt_limit_rad", "must be 0..180 and 0..90 degrees");
  if (!within(head.pan_amplitude_rad, 0, head.pan_limit_rad) ||
      !within(head.tilt_amplitude_rad, 0, head.tilt_limit_rad))
    return refuse("head.pan_amplitude_rad/tilt_amplitude_rad", "must be within the joint's limit");
  if (!(head.max_rate_rad_s > 0) || head.max_rate_rad_s > 120 * kRadPerDeg)
    return refuse("head.max_rate_rad_s", "must be in (0, 120] degrees per second");
  if (!within(head.pan_frequency_hz, 0, 10) || !within(head.tilt_frequency_hz, 0, 10))
    return refuse("head.pan_frequency_hz/tilt_frequency_hz", "must be 0..10 Hz");
  if (head.profile == HeadProfile::kSinusoid && std::max(head.pan_amplitude_rad * head.pan_frequency_hz,
                                                         head.tilt_amplitude_rad * head.tilt_frequency_hz) *
                                                        2 * std::numbers::pi >
                                                    head.max_rate_rad_s * (1 + 1e-9))
    return refuse("head.pan_frequency_hz/tilt_frequency_hz", "swing faster than head.max_rate_rad_s allows");
  if (head.step_period_s * head.max_rate_rad_s <
      2 * std::max(head.pan_amplitude_rad, head.tilt_amplitude_rad))
    return refuse("head.step_period_s", "is too short to move between two targets at head.max_rate_rad_s");
  if (!within(head.rate_hz, 1, 1000)) return refuse("head.rate_hz", "must be 1..1000 Hz");
  if (!within(head.angle_noise_rad, 0, kRadPerDeg))
    return refuse("head.angle_noise_rad", "must be 0..1 degree");
  if (std::abs(head.clock_skew_ppm) > 1000) return refuse("head.clock_skew_ppm", "must be within +-1000 ppm");
  if (head.latency_ns < 0 || head.jitter_mean_ns < 0)
    return refuse("head.latency_ns/jitter_mean_ns", "must not be negative");
  if (!within(static_cast<double>(head.stamp_lag_ns), -1e9, 1e9))
    return refuse("head.stamp_lag_ns", "must be within +-1 s");
  if (head.first_sample_us > 0 || static_cast<std::uint64_t>(-head.first_sample_us) > head.clock_offset_us)
    return refuse("head.first_sample_us", "must not be positive, nor reach back before the counter's zero");
  if (!within(head.pan_axis_below_camera_m, 0, 1))
    return refuse("head.pan_axis_below_camera_m", "must be 0..1 m");
  return {};
}

}  // namespace ravon::mocks::sim
