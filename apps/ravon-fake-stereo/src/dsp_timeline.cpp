#include "fake_stereo/dsp_timeline.hpp"

#include <cmath>

namespace ravon::fake_stereo {
namespace {

std::uint64_t counter_mask(const hal::DeviceTime& clock) {
  return clock.counter_bits < 64 ? (std::uint64_t{1} << clock.counter_bits) - 1 : ~std::uint64_t{0};
}

// The counter one step on from `last`, that step being the one from `before` to `last`, across a wrap too.
std::uint64_t continued(const hal::DeviceTime& before, const hal::DeviceTime& last) {
  const std::uint64_t mask = counter_mask(last);
  return (last.ticks + ((last.ticks - before.ticks) & mask)) & mask;
}

}  // namespace

hal::WheelSample DspTimeline::repeated(std::size_t index, std::int64_t cycle) const {
  hal::WheelSample sample = samples[index];
  for (std::size_t wheel = 0; wheel < sample.ticks.size(); ++wheel) {
    sample.ticks[wheel] += cycle * ticks_per_cycle[wheel];
  }
  hal::DeviceTime& device = sample.stamps.device;
  device.ticks =
      (device.ticks + static_cast<std::uint64_t>(cycle) * device_ticks_per_cycle) & counter_mask(device);
  sample.sequence += static_cast<std::uint32_t>(static_cast<std::uint64_t>(cycle) * samples.size());
  return sample;
}

hal::Result<DspTimeline> sim_dsp_timeline(const SourceOptions& options, std::size_t frames) {
  auto world = create_sim_world(options);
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
  // The drive ends with its last frame, a frame period before the cycle does: the DSP goes on rolling as
  // it last did, so that it has no hole where the cycle repeats.
  const std::int64_t sample_period_ns = (timeline.offset_ns.back() - timeline.offset_ns.front()) /
                                        static_cast<std::int64_t>(timeline.samples.size() - 1);
  while (timeline.offset_ns.back() + sample_period_ns < timeline.cycle_ns) {
    const std::size_t n = timeline.samples.size();
    const hal::WheelSample& before = timeline.samples[n - 2];
    hal::WheelSample next = timeline.samples[n - 1];
    for (std::size_t wheel = 0; wheel < next.ticks.size(); ++wheel) {
      next.ticks[wheel] += next.ticks[wheel] - before.ticks[wheel];
    }
    next.stamps.device.ticks = continued(before.stamps.device, next.stamps.device);
    ++next.sequence;
    timeline.samples.push_back(next);
    timeline.offset_ns.push_back(timeline.offset_ns.back() + sample_period_ns);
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
  const std::uint64_t window_ticks = (back.stamps.device.ticks - clock.ticks) & counter_mask(clock);
  timeline.device_ticks_per_cycle =
      static_cast<std::uint64_t>(std::llround(static_cast<double>(window_ticks) * cycles_spanned));
  return timeline;
}

}  // namespace ravon::fake_stereo
