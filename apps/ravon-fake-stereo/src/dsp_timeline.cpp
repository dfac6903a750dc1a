#include "fake_stereo/dsp_timeline.hpp"

#include <cmath>

#include "mocks/sim/world.hpp"

namespace ravon::fake_stereo {

hal::WheelSample DspTimeline::repeated(std::size_t index, std::int64_t cycle) const {
  hal::WheelSample sample = samples[index];
  for (std::size_t wheel = 0; wheel < sample.ticks.size(); ++wheel) {
    sample.ticks[wheel] += cycle * ticks_per_cycle[wheel];
  }
  hal::DeviceTime& device = sample.stamps.device;
  device.ticks +=
      static_cast<std::uint64_t>(cycle) * device_ticks_per_cycle;  // unsigned: wraps as counters do
  if (device.counter_bits < 64) device.ticks &= (std::uint64_t{1} << device.counter_bits) - 1;
  sample.sequence += static_cast<std::uint32_t>(static_cast<std::uint64_t>(cycle) * samples.size());
  return sample;
}

hal::Result<DspTimeline> sim_dsp_timeline(const SourceOptions& options, std::size_t frames) {
  mocks::sim::SimConfig config;
  config.seed = options.sim_seed;
  auto scenario = mocks::sim::scenario_from_name(options.sim_scenario);
  if (!scenario) return tl::unexpected(scenario.error());
  config.scenario = *scenario;
  auto world = mocks::sim::SimWorld::create(config);
  if (!world) return tl::unexpected(world.error());
  const mocks::sim::SimWorld& sim = **world;
  if (frames < 2 || options.first_frame + frames > sim.frame_count()) {
    return hal::make_error(hal::ErrorCode::kConfig, "the simulated DSP needs at least two served frames");
  }
  DspTimeline timeline;
  const std::int64_t first_ns = sim.frame_true_ns(options.first_frame);
  const std::int64_t last_ns = sim.frame_true_ns(options.first_frame + frames - 1);
  timeline.frame_period_ns = (last_ns - first_ns) / static_cast<std::int64_t>(frames - 1);
  timeline.cycle_ns = timeline.frame_period_ns * static_cast<std::int64_t>(frames);
  const auto& samples = sim.wheels().samples();
  const auto& true_ns = sim.wheels().true_ns();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::int64_t offset = true_ns[i] - first_ns;
    if (offset < 0 || offset >= timeline.cycle_ns) continue;
    timeline.samples.push_back(samples[i]);
    timeline.offset_ns.push_back(offset);
  }
  if (timeline.samples.size() < 2) {
    return hal::make_error(hal::ErrorCode::kConfig, "the simulated world has no DSP samples over the frames");
  }
  // A repetition goes on where the cycle ends: the ticks and the DSP clock advance at the cycle's own rate.
  const hal::WheelSample& front = timeline.samples.front();
  const hal::WheelSample& back = timeline.samples.back();
  const double cycles_spanned = static_cast<double>(timeline.cycle_ns) /
                                static_cast<double>(timeline.offset_ns.back() - timeline.offset_ns.front());
  for (std::size_t wheel = 0; wheel < front.ticks.size(); ++wheel) {
    timeline.ticks_per_cycle[wheel] =
        std::llround(static_cast<double>(back.ticks[wheel] - front.ticks[wheel]) * cycles_spanned);
  }
  const hal::DeviceTime& clock = front.stamps.device;
  const std::uint64_t mask =
      clock.counter_bits < 64 ? (std::uint64_t{1} << clock.counter_bits) - 1 : ~std::uint64_t{0};
  const std::uint64_t window_ticks = (back.stamps.device.ticks - clock.ticks) & mask;  // across a wrap too
  timeline.device_ticks_per_cycle =
      static_cast<std::uint64_t>(std::llround(static_cast<double>(window_ticks) * cycles_spanned));
  return timeline;
}

}  // namespace ravon::fake_stereo
