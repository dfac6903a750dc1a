// Stereo pairs per second from the simulated world (both views, plus left depth and object-id readback and
// the sensor model), at 640x480 and KITTI's 1226x370, with disturbers covering 20% of the view.
#include <benchmark/benchmark.h>

#include <ctime>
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
  // llvmpipe renders on its own threads: the process CPU time shows the cost independent of machine load.
  timespec cpu_start{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu_start);
  for (auto _ : state) {
    auto frame = (*world)->next_frame();
    if (!frame) {
      (*world)->rewind();
      frame = (*world)->next_frame();
    }
    benchmark::DoNotOptimize(frame);
  }
  timespec cpu_end{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu_end);
  const double cpu_s = static_cast<double>(cpu_end.tv_sec - cpu_start.tv_sec) +
                       static_cast<double>(cpu_end.tv_nsec - cpu_start.tv_nsec) * 1e-9;
  state.counters["process_cpu_ms_per_pair"] = 1e3 * cpu_s / static_cast<double>(state.iterations());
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
