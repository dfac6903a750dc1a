#pragma once
// Configuration of the simulated world (mocks/sim). Units: metres, radians, seconds unless a name says
// otherwise (_ns, _us, _ppm, _hz). Frames:
//  - world W: z up, origin on the ground at the vehicle's start, x along the start heading, y left;
//  - vehicle V: x forward, y left, z up, origin on the ground midway between the four wheel contact points;
//  - camera C (left camera; the right one is `baseline_m` along +x_C): x right, y down, z forward.
// The camera sits at (camera_forward_m, +baseline_m/2, camera_height_m) in V, looking along +x_V, pitched
// down by camera_pitch_down_rad (see SimWorld::calibration().body_from_left).
#include <array>
#include <cstdint>
#include <string_view>

#include "hal/result.hpp"
#include "mocks/sim/head.hpp"

namespace ravon::mocks::sim {

// track20: ~20 m S-curve over rolling ground (the paper's benchmark length); loop: a ~78 m closed loop;
// stop: drive, stand still for 5 s, drive on; slip: wheel slip, then 3 s stuck with spinning wheels.
enum class Scenario { kTrack20, kLoop, kStop, kSlip };

const char* to_string(Scenario scenario);
hal::Result<Scenario> scenario_from_name(std::string_view name);  // "track20", "loop", "stop", "slip"

struct RigConfig {
  int width = 640;
  int height = 480;
  double fx = 500, fy = 500;
  double cx = 319.5, cy = 239.5;  // OpenCV convention: pixel (0,0)'s centre is at (0,0)
  double baseline_m = 0.3;
  // Radial-tangential distortion (k1, k2, p1, p2, k3) applied to both images by remapping; all zero gives
  // rectified pinhole images. Ground truth (depth, mask, flow) always refers to the undistorted pinhole view.
  std::array<double, 5> distortion{};
  double frame_rate_hz = 10;      // on the camera's own clock
  double camera_height_m = 1.5;   // above the vehicle origin (the ground)
  double camera_forward_m = 0.5;  // ahead of the vehicle origin
  double camera_pitch_down_rad = 0.1;
};

// Independently moving objects: walkers, a crossing vehicle, swaying branches and grass patches.
struct DisturberConfig {
  // Target share (0..1) of the left image covered by disturbers; 0 disables them. Their distance to the
  // camera is steered every frame from the share measured in the previous frame, so the share holds on
  // average over a drive (it settles within a few frames).
  double coverage = 0;
};

struct SensorConfig {
  double noise_sigma = 1.5;  // grey levels, Gaussian, per pixel and frame
  double gain_drift = 0.08;  // amplitude of the slow gain drift (fraction)
  double gain_drift_period_s = 23;
  int exposure_jumps = 3;           // sudden exposure changes during a drive
  double exposure_jump_max = 0.25;  // each jump multiplies the gain by 1 +- up to this
  int motion_blur_samples = 1;      // >1 averages that many renders over the exposure time
  double exposure_time_s = 0.008;
};

struct CameraClockConfig {
  std::int64_t offset_ns = 12'345'678'901;  // device ticks at true time 0
  double skew_ppm = 40;                     // device clock runs this much fast (|skew| <= 100)
  std::int64_t latency_ns = 4'000'000;      // constant transport latency to the host
  double jitter_mean_ns = 800'000;          // plus exponentially distributed jitter with this mean
  std::int64_t host_epoch_ns = 1'767'225'600'000'000'000;  // host clock at true time 0 (2026-01-01)
};

enum class SteeringMode { kFourWheel, kAckermannFront, kSkid };

struct WheelConfig {
  SteeringMode steering = SteeringMode::kFourWheel;
  double wheel_radius_m = 0.32;
  int ticks_per_revolution = 2048;
  double wheelbase_m = 1.6;
  double track_m = 1.2;
  double rate_hz = 100;                 // DSP samples, on the DSP's own clock
  double speed_noise = 0.01;            // per-wheel relative speed noise per sample (Gaussian sigma)
  double steering_noise_rad = 0.002;    // Gaussian, per sample
  double steering_quantum_rad = 0.001;  // the DSP's steering resolution
  std::uint64_t clock_offset_us = 4'294'000'000;  // DSP counter at true time 0 (wraps 2^32 after ~1 s)
  double clock_skew_ppm = -60;
  std::int64_t latency_ns = 1'500'000;
  double jitter_mean_ns = 300'000;
};

struct SceneConfig {
  int terrain_texture_size = 2048;  // power of two
  int atlas_size = 2048;            // power of two, holds 4x4 material tiles
  double terrain_cell_m = 0.5;      // terrain mesh spacing
  double margin_m = 60;             // terrain and scenery extend this far beyond the drive
};

struct SimConfig {
  std::uint64_t seed = 1;
  Scenario scenario = Scenario::kTrack20;
  RigConfig rig;
  DisturberConfig disturbers;
  SensorConfig sensor;
  CameraClockConfig camera_clock;
  WheelConfig wheels;
  SceneConfig scene;
  HeadConfig head;  // the cameras on a pan/tilt unit; kFixed: the fixed camera of `rig`
};

// Checks every value; the error names the offending key (e.g. "rig.fx") and what is wrong.
hal::Status validate(const SimConfig& config);

}  // namespace ravon::mocks::sim
