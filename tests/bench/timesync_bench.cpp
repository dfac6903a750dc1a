// Cost of timesync's hot paths: one ClockMapper update (per camera frame or DSP sample), one odometry push
// (the CAN thread) and one lookup (the pairing thread). Accuracy is scored by ravon-clock-eval, not here.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "timesync/clock_mapper.hpp"
#include "timesync/odometry_history.hpp"

namespace {

using ravon::hal::DeviceTime;
using ravon::hal::HostTime;

struct Stamp {
  DeviceTime device;
  HostTime arrival;
};

std::vector<Stamp> stream(double rate_hz, std::size_t count) {
  std::mt19937_64 random(7);
  std::exponential_distribution<double> jitter(1.0 / 2e-3);
  std::vector<Stamp> out;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    out.push_back({DeviceTime{static_cast<std::uint64_t>(std::llround((100.0 + t * (1 + 60e-6)) * 1e9)),
                              1'000'000'000, 64},
                   HostTime{1'765'000'000'000'000'000 + std::llround((t + 1e-3 + jitter(random)) * 1e9)}});
  }
  return out;
}

// A mapper that has seen a full window already, then one update per iteration.
void BM_ClockMapperUpdate(benchmark::State& state) {
  const double rate_hz = static_cast<double>(state.range(0));
  const std::vector<Stamp> stamps = stream(rate_hz, static_cast<std::size_t>(rate_hz * 120));
  auto mapper = ravon::timesync::ClockMapper::create({});
  const std::size_t warm = static_cast<std::size_t>(rate_hz * 40);
  for (std::size_t i = 0; i < warm; ++i)
    benchmark::DoNotOptimize(mapper->update(stamps[i].device, stamps[i].arrival));
  std::size_t i = warm;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mapper->update(stamps[i].device, stamps[i].arrival));
    if (++i == stamps.size()) {
      state.PauseTiming();
      mapper = ravon::timesync::ClockMapper::create({});
      for (i = 0; i < warm; ++i)
        benchmark::DoNotOptimize(mapper->update(stamps[i].device, stamps[i].arrival));
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_ClockMapperUpdate)->Arg(30)->Arg(1000);

ravon::hal::OdometrySample odometry(std::int64_t index) {
  ravon::hal::OdometrySample s;
  s.stamps.system = ravon::hal::SystemTime{index * 10'000'000};
  s.pose = {static_cast<double>(index) * 0.01, 0.0, static_cast<double>(index) * 1e-3};
  s.covariance = {1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-5};
  return s;
}

void BM_OdometryPush(benchmark::State& state) {
  auto history = ravon::timesync::OdometryHistory::create({2048, 100'000'000});
  std::int64_t index = 0;
  for (auto _ : state) benchmark::DoNotOptimize(history.value()->push(odometry(index++)));
}
BENCHMARK(BM_OdometryPush);

void BM_OdometryLookup(benchmark::State& state) {
  auto history = ravon::timesync::OdometryHistory::create({2048, 100'000'000});
  for (std::int64_t i = 0; i < 4096; ++i) (void)history.value()->push(odometry(i));
  std::mt19937_64 random(3);
  std::uniform_int_distribution<std::int64_t> when(2100 * 10'000'000LL, 4095 * 10'000'000LL);
  for (auto _ : state)
    benchmark::DoNotOptimize(history.value()->lookup(ravon::hal::SystemTime{when(random)}));
}
BENCHMARK(BM_OdometryLookup);

}  // namespace

BENCHMARK_MAIN();
