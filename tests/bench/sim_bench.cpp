// Stereo pairs per second from the simulated world (both views, plus left depth and object-id readback and
// the sensor model), at 640x480 and KITTI's 1226x370, with disturbers covering 20% of the view.
#include <benchmark/benchmark.h>

#include <memory>

#include "mocks/sim/world.hpp"

namespace {

using ravon::mocks::sim::SimConfig;
using ravon::mocks::sim::SimWorld;

void render_pairs(benchmark::State& state, int width, int height, double fx) {
  SimConfig config;
  config.scenario = ravon::mocks::sim::Scenario::kLoop;
  config.rig.width = width;
  config.rig.height = height;
  config.rig.fx = config.rig.fy = fx;
  config.rig.cx = (width - 1) / 2.0;
  config.rig.cy = (height - 1) / 2.0;
  config.disturbers.coverage = 0.2;
  auto world = SimWorld::create(config);
  if (!world) {
    state.SkipWithError(world.error().message.c_str());
    return;
  }
  for (auto _ : state) {
    auto frame = (*world)->next_frame();
    if (!frame) {
      (*world)->rewind();
      frame = (*world)->next_frame();
    }
    benchmark::DoNotOptimize(frame);
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SimStereoPair640x480(benchmark::State& state) {
  render_pairs(state, 640, 480, 500);
}
void BM_SimStereoPair1226x370(benchmark::State& state) {
  render_pairs(state, 1226, 370, 707);
}

BENCHMARK(BM_SimStereoPair640x480)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.5)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_SimStereoPair1226x370)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.5)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
