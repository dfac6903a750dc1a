#include "mocks/sim/config.hpp"

#include <cmath>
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
  return {};
}

}  // namespace ravon::mocks::sim
