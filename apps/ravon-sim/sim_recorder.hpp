#pragma once
// Renders a simulated drive into an ASL recording: both cameras with their raw stamps, the disturber
// mask, the vehicle's ground truth, the encoder DSP's wheel samples and the CAN frames that carry them.
#include <cstdint>
#include <filesystem>
#include <functional>

#include "hal/result.hpp"
#include "mocks/sim/world.hpp"

namespace ravon::apps {

struct SimRecordingSummary {
  std::size_t frames = 0;
  std::size_t wheel_samples = 0;
  std::size_t can_frames = 0;
  double mean_disturber_share = 0;
  double seconds = 0;  // wall time spent rendering and writing
};

// Called after each frame with (frames written, frames in the drive).
using Progress = std::function<void(std::size_t, std::size_t)>;

hal::Result<SimRecordingSummary> record_simulation(mocks::sim::SimWorld& world,
                                                   const std::filesystem::path& root, std::size_t max_frames,
                                                   const Progress& progress);

}  // namespace ravon::apps
