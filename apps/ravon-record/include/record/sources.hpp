#pragma once
// What ravon-record records from: the cameras and CAN bus a rig file names, the simulated world (its
// stereo camera and its encoder DSP's frames on a mock bus), or paced synthetic pairs for the throughput
// check.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/can/wheel_geometry.hpp"
#include "hal/calibration.hpp"
#include "hal/can_bus.hpp"
#include "hal/result.hpp"
#include "hal/stereo_camera.hpp"
#include "mocks/sim/config.hpp"
#include "rig/rig_config.hpp"

namespace ravon::record {

struct RecordSources {
  std::unique_ptr<hal::StereoCamera> camera;
  std::unique_ptr<hal::CanBus> can;  // null: no CAN stream
  hal::StereoCalibration calibration;
  std::optional<drivers::can::WheelGeometry> wheels;
  drivers::can::DspDecoderConfig decoder;
  std::vector<std::filesystem::path> copies;  // files copied into the recording (the rig file, ...)
  std::string rig_yaml;  // a rig file written into the recording as rig.yaml, when none is copied
  std::string description;
};

hal::Result<hal::StereoCalibration> load_calibration(const rig::CalibrationFile& file);
hal::Result<std::unique_ptr<hal::CanBus>> open_can_bus(const rig::CanConfig& can);

// Everything a rig file describes; `rig_file` is copied into the recording as rig.yaml.
hal::Result<RecordSources> open_rig_sources(const rig::RigConfig& rig, const std::filesystem::path& rig_file);

// The simulated world in real time (paced) or as fast as it renders, with its DSP on a mock bus; its rig
// (rig::simulated_rig_yaml) goes into the recording.
hal::Result<RecordSources> open_sim_sources(const mocks::sim::SimConfig& config, bool paced);

struct SyntheticSourceOptions {
  int width = 1241;
  int height = 376;
  double rate_hz = 30;
  std::size_t frames = 450;
  std::size_t distinct = 30;  // pairs generated up front and served in turn
};
// Synthetic Mono8 pairs released at rate_hz on the wall clock, host-stamped on release.
hal::Result<RecordSources> open_synthetic_sources(const SyntheticSourceOptions& options);

}  // namespace ravon::record
