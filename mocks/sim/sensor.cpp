#include "sensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mocks/sim/random.hpp"

namespace ravon::mocks::sim {
namespace {
constexpr std::size_t kTableSize = 1u << 16;
}

SensorModel::SensorModel(std::uint64_t seed, const SensorConfig& config, double duration_s)
    : config_(config), seed_(seed) {
  Rng rng(seed, Stream::kExposure);
  drift_phase_ = rng.uniform(0, 2 * std::numbers::pi);
  for (int i = 0; i < config.exposure_jumps; ++i)
    jumps_.push_back({rng.uniform(0.1, 0.95) * duration_s,
                      1.0 + rng.uniform(-config.exposure_jump_max, config.exposure_jump_max)});
  Rng noise(seed, Stream::kImageNoise);
  gaussian_.resize(kTableSize);
  for (float& value : gaussian_) value = static_cast<float>(noise.normal(config.noise_sigma));
}

double SensorModel::gain(double t_s) const {
  double gain = 1.0 + config_.gain_drift *
                          std::sin(2 * std::numbers::pi * t_s / config_.gain_drift_period_s + drift_phase_);
  for (const Jump& jump : jumps_)
    if (t_s >= jump.t_s) gain *= jump.factor;
  return gain;
}

void SensorModel::expose(std::span<const std::uint8_t> in, std::span<std::uint8_t> out, double gain,
                         std::uint64_t frame, int view) const {
  std::uint64_t state = stream_seed(seed_, Stream::kImageNoise, frame * 2 + static_cast<std::uint64_t>(view));
  const auto g = static_cast<float>(gain);
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (i % 4 == 0) {
      state += 0x9E3779B97F4A7C15ull;
      bits = splitmix64(state);
    }
    const float noise = gaussian_[bits & (kTableSize - 1)];
    bits >>= 16;
    const float value = g * static_cast<float>(in[i]) + noise;
    out[i] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0l, 255l));
  }
}

}  // namespace ravon::mocks::sim
