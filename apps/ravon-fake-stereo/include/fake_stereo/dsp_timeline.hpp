#pragma once
// The encoder DSP's samples that go with the frames a fake camera pair serves: one cycle of the source,
// each sample at its offset after the first served frame, and how a repetition of the cycle continues
// the DSP's clock, its cumulative ticks and its sequence, as the cameras' stamps continue.
#include <array>
#include <cstdint>
#include <vector>

#include "fake_stereo/source.hpp"
#include "hal/result.hpp"
#include "hal/wheels.hpp"

namespace ravon::fake_stereo {

struct DspTimeline {
  std::vector<hal::WheelSample> samples;
  std::vector<std::int64_t> offset_ns;  // source time after the first served frame, increasing
  std::int64_t frame_period_ns = 0;     // the source's frame period on the same time base
  std::int64_t cycle_ns = 0;            // frames served x frame_period_ns
  std::array<std::int64_t, hal::WheelSample::kMaxWheels> ticks_per_cycle{};
  std::uint64_t device_ticks_per_cycle = 0;

  // Sample `index` in repetition `cycle` of the source.
  hal::WheelSample repeated(std::size_t index, std::int64_t cycle) const;
};

// The simulated world's DSP (--source sim) over the `frames` frames served from options.first_frame on.
hal::Result<DspTimeline> sim_dsp_timeline(const SourceOptions& options, std::size_t frames);

}  // namespace ravon::fake_stereo
