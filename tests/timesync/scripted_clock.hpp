#pragma once
// A scripted device clock for the mapper tests: true time advances by a fixed period, the device counts with
// a skew, and each arrival is the true time plus a latency plus a seeded exponential jitter.
#include <cmath>
#include <cstdint>
#include <random>

#include "hal/time.hpp"

namespace ravon::timesync::testing {

struct ScriptedSample {
  hal::DeviceTime device;
  hal::HostTime arrival;
  std::int64_t true_ns = 0;
};

class ScriptedClock {
 public:
  ScriptedClock(double skew_ppm, std::uint64_t seed) : skew_(skew_ppm * 1e-6), random_(seed) {}

  double period_s = 1.0 / 30.0;
  double latency_s = 1e-3;
  double jitter_mean_s = 2e-3;
  double device_start_s = 500.0;
  std::uint64_t ticks_per_second = 1'000'000'000;
  std::uint8_t counter_bits = 64;

  ScriptedSample next(double extra_delay_s = 0) {
    const double t = static_cast<double>(index_++) * period_s;
    const double device_s = device_start_s + (t - device_epoch_t_) * (1.0 + skew_);
    ScriptedSample s;
    s.true_ns = kStartNs + std::llround(t * 1e9);
    const double jitter = std::exponential_distribution<double>(1.0 / jitter_mean_s)(random_);
    s.arrival.ns = s.true_ns + std::llround((latency_s + jitter + extra_delay_s) * 1e9);
    const auto ticks =
        static_cast<std::uint64_t>(std::floor(device_s * static_cast<double>(ticks_per_second)));
    const std::uint64_t mask = counter_bits >= 64 ? ~0ULL : (1ULL << counter_bits) - 1;
    s.device = hal::DeviceTime{ticks & mask, ticks_per_second, counter_bits};
    return s;
  }
  // The device reboots: its counter restarts from `device_s` at the next sample.
  void reboot(double device_s) {
    device_epoch_t_ = static_cast<double>(index_) * period_s;
    device_start_s = device_s;
  }
  // Moves the device counter by `seconds` from the next sample on.
  void jump(double seconds) { device_start_s += seconds; }

  static constexpr std::int64_t kStartNs = 1'765'000'000'000'000'000;

 private:
  double skew_;
  std::mt19937_64 random_;
  std::size_t index_ = 0;
  double device_epoch_t_ = 0;
};

}  // namespace ravon::timesync::testing
